#include <optional>
#include <set>
#include <string>

#include <groundhog/io/text_format.h>

#include "model_formats.h"

namespace groundhog::io::detail {
namespace {

using conditioning::AssociativeCue;
using conditioning::CellIndex;
using conditioning::LayerKeying;
using conditioning::PearceHallModel;

const char* keying_name(LayerKeying keying) {
  return keying == LayerKeying::kHourOfDay ? "hour_of_day" : "weekday_hour";
}

LayerKeying read_keying(TextReader& in) {
  const auto& words = in.next("the keying line");
  if (words.size() != 2 || words[0] != "keying")
    in.fail("expected 'keying hour_of_day' or 'keying weekday_hour'");
  if (words[1] == "hour_of_day") return LayerKeying::kHourOfDay;
  if (words[1] == "weekday_hour") return LayerKeying::kWeekdayHour;
  in.fail("unknown keying '" + std::string(words[1]) + "' (expected hour_of_day or weekday_hour)");
}

int read_layer(const TextReader& in, const PearceHallModel& model,
               const std::vector<std::string_view>& words) {
  const bool by_weekday = model.keying() == LayerKeying::kWeekdayHour;
  in.expect_words(words, by_weekday ? 3 : 2, by_weekday ? "layer WEEKDAY HOUR" : "layer HOUR");
  Weekday weekday = Weekday::kMonday;
  if (by_weekday) {
    const std::optional<Weekday> parsed = parse_weekday(words[1]);
    if (!parsed) in.fail("unknown weekday '" + std::string(words[1]) + "' (expected Mon..Fri)");
    weekday = *parsed;
  }
  const int hour = in.number<int>(words.back(), "layer hour");
  if (hour < 0 || hour >= kHoursPerDay) in.fail("layer hour must be in 0..23, not " + std::to_string(hour));
  return model.layer_of(weekday, hour);
}

}  // namespace

std::string format_pearce_hall(const PearceHallModel& model) {
  std::string out = model_header(model);
  out += "keying " + std::string(keying_name(model.keying())) + "\n";
  std::size_t count = 0;
  for (int layer = 0; layer < model.layer_count(); ++layer) {
    const auto cues = model.sorted_cues(layer);
    if (cues.empty()) continue;
    out += "layer ";
    if (model.keying() == LayerKeying::kWeekdayHour)
      out += std::string(weekday_name(model.weekday_of_layer(layer))) + " ";
    out += std::to_string(model.hour_of_layer(layer)) + "\n";
    for (const auto& [cell, cue] : cues) {
      out += "cue " + std::to_string(cell.x) + " " + std::to_string(cell.y) + " " + format_number(cue.v) +
             " " + format_number(cue.alpha) + "\n";
    }
    count += cues.size();
  }
  out += "end " + std::to_string(count) + "\n";
  return out;
}

std::unique_ptr<PearceHallModel> parse_pearce_hall(TextReader& in, const std::string& source,
                                                   const conditioning::LearningConfig& learning,
                                                   const conditioning::ConditioningConfig& config,
                                                   const conditioning::Grid& grid) {
  const LayerKeying keying = read_keying(in);
  if (keying != config.keying) {
    throw InputError(source + ": the memory's keying (" + keying_name(keying) + ") is not the scenario's (" +
                     keying_name(config.keying) + ")");
  }
  auto model = std::make_unique<PearceHallModel>(learning.pearce_hall, config, grid);
  std::optional<int> layer;
  std::set<int> seen;
  std::size_t read = 0;
  while (true) {
    const auto& words = in.next("'end'");
    if (words[0] == "end") {
      in.end(words, read, "CUE_COUNT");
      return model;
    }
    if (words[0] == "layer") {
      layer = read_layer(in, *model, words);
      if (!seen.insert(*layer).second) in.fail("layer appears twice");
      continue;
    }
    if (words[0] != "cue")
      in.fail("unknown line '" + std::string(words[0]) + "' (expected layer, cue or end)");
    if (!layer) in.fail("a cue line before any layer line");
    in.expect_words(words, 5, "cue X Y V ALPHA");
    const CellIndex cell = in.cell(words, 1, grid);
    AssociativeCue cue;
    cue.v = in.number<double>(words[3], "V");
    if (cue.v < 0.0 || cue.v > 100.0) in.fail("V must be in 0..100, not " + std::string(words[3]));
    cue.alpha = in.number<double>(words[4], "the associability");
    if (cue.alpha < 0.0 || cue.alpha > 1.0)
      in.fail("the associability must be in 0..1, not " + std::string(words[4]));
    if (model->find(*layer, cell) != nullptr) {
      in.fail("cell (" + std::to_string(cell.x) + ", " + std::to_string(cell.y) +
              ") appears twice in this layer");
    }
    model->set(*layer, cell, cue);
    ++read;
  }
}

}  // namespace groundhog::io::detail
