#include <cmath>
#include <optional>
#include <string>

#include <groundhog/io/text_format.h>

#include "model_formats.h"

namespace groundhog::io::detail {
namespace {

using conditioning::CellIndex;
using conditioning::CompoundModel;
using conditioning::Cue;
using conditioning::CueKind;

// V of a cue is refused beyond ten times the largest lambda_present: the sum is bounded by lambda, and a
// cue only strays past it when another cancels it.
constexpr double kVBound = 1000.0;

const char* cue_word(CueKind kind) {
  switch (kind) {
    case CueKind::kPlace:
      return "place";
    case CueKind::kHour:
      return "hour";
    case CueKind::kWeekdayHour:
      return "weekday_hour";
  }
  return "?";
}

const char* salience_option(CueKind kind) {
  switch (kind) {
    case CueKind::kPlace:
      return "alpha_place";
    case CueKind::kHour:
      return "alpha_hour";
    case CueKind::kWeekdayHour:
      return "alpha_weekday_hour";
  }
  return "?";
}

// How a line names a cue: "place", "hour 8", "weekday_hour Mon 8".
std::string cue_text(const Cue& cue) {
  std::string text = cue_word(cue.kind);
  if (cue.kind == CueKind::kWeekdayHour) {
    text += ' ';
    text += weekday_name(cue.weekday);
  }
  if (cue.kind != CueKind::kPlace) {
    text += ' ';
    text += std::to_string(cue.hour);
  }
  return text;
}

std::string cell_text(CellIndex cell) {
  std::string text = "(";
  text += std::to_string(cell.x);
  text += ", ";
  text += std::to_string(cell.y);
  text += ')';
  return text;
}

// The cue a line names from words[1], and the index of its cell's first word; nothing for a line that is
// not a cue.
std::optional<std::pair<Cue, std::size_t>> read_cue(const TextReader& in,
                                                    const std::vector<std::string_view>& words) {
  const auto hour = [&](std::string_view word) {
    const int h = in.number<int>(word, "the cue's hour");
    if (h < 0 || h >= kHoursPerDay) in.fail("the cue's hour must be in 0..23, not " + std::to_string(h));
    return h;
  };
  if (words[0] == "place") {
    in.expect_words(words, 4, "place X Y V");
    return std::pair{Cue{CueKind::kPlace, 0}, std::size_t{1}};
  }
  if (words[0] == "hour") {
    in.expect_words(words, 5, "hour HOUR X Y V");
    return std::pair{Cue{CueKind::kHour, hour(words[1])}, std::size_t{2}};
  }
  if (words[0] == "weekday_hour") {
    in.expect_words(words, 6, "weekday_hour WEEKDAY HOUR X Y V");
    const std::optional<Weekday> weekday = parse_weekday(words[1]);
    if (!weekday) in.fail("unknown weekday '" + std::string(words[1]) + "' (expected Mon..Fri)");
    return std::pair{Cue{CueKind::kWeekdayHour, hour(words[2]), *weekday}, std::size_t{3}};
  }
  return std::nullopt;
}

}  // namespace

std::string format_compound(const CompoundModel& model) {
  std::string out = model_header(model);
  const auto cues = model.sorted_cues();
  for (const conditioning::StoredCue& c : cues) {
    out += cue_text(c.cue) + " " + std::to_string(c.cell.x) + " " + std::to_string(c.cell.y) + " " +
           format_number(c.v) + "\n";
  }
  out += "end " + std::to_string(cues.size()) + "\n";
  return out;
}

std::unique_ptr<CompoundModel> parse_compound(TextReader& in, const conditioning::LearningConfig& learning,
                                              const conditioning::ConditioningConfig& config,
                                              const conditioning::Grid& grid, bool check_saliences) {
  auto model = std::make_unique<CompoundModel>(learning.compound, config, grid);
  std::size_t read = 0;
  while (true) {
    const auto& words = in.next("'end'");
    if (words[0] == "end") {
      in.end(words, read, "CUE_COUNT");
      return model;
    }
    const auto cue = read_cue(in, words);
    if (!cue) {
      in.fail("unknown line '" + std::string(words[0]) + "' (expected place, hour, weekday_hour or end)");
    }
    const auto [which, first] = *cue;
    if (check_saliences && !model->presents(which.kind)) {
      in.fail(std::string("a ") + cue_word(which.kind) + " cue, but learning.rw_compound." +
              salience_option(which.kind) + " is 0: no trial presents it");
    }
    const CellIndex cell = in.cell(words, first, grid);
    const double v = in.number<double>(words[first + 2], "V");
    if (!(std::abs(v) <= kVBound)) in.fail("V must be in -1000..1000, not " + std::string(words[first + 2]));
    if (model->find(which, cell))
      in.fail("cue '" + cue_text(which) + "' of cell " + cell_text(cell) + " appears twice");
    model->set(which, cell, v);
    ++read;
  }
}

}  // namespace groundhog::io::detail
