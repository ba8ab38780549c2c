#include <cmath>
#include <string>

#include <groundhog/io/text_format.h>

#include "model_formats.h"

namespace groundhog::io::detail {
namespace {

using conditioning::CellIndex;
using conditioning::LayerKeying;

// A count of at least `least`.
// Counts up to 2^53, which doubles hold exactly and a run can add to without overflow.
constexpr std::int64_t kMaxCount = std::int64_t{1} << 53;

std::int64_t count(const TextReader& in, std::string_view word, const char* what, std::int64_t least) {
  const auto n = in.number<std::int64_t>(word, what);
  if (n < least || n > kMaxCount) {
    in.fail(std::string(what) + " must be in " + std::to_string(least) + ".." + std::to_string(kMaxCount) +
            ", not " + std::string(word));
  }
  return n;
}

// Sums may exceed the count they sum by rounding alone.
bool within(std::complex<double> sum, std::int64_t count) {
  return std::abs(sum) <= static_cast<double>(count) * (1.0 + 1e-9);
}

}  // namespace

std::string format_frequency(const conditioning::FrequencyModel& model) {
  std::string out = model_header(model);
  out += "keying " + std::string(keying_name(model.keying())) + "\n";
  int layer = -1;
  for (const auto& [key, counts] : model.counts()) {
    if (key.first != layer) {
      layer = key.first;
      out += layer_line(model.keying(), layer);
    }
    out += "cell " + cell_words(model.grid().from_linear(key.second)) + " " + std::to_string(counts.events) +
           " " + std::to_string(counts.passes) + "\n";
  }
  out += "end " + std::to_string(model.counts().size()) + "\n";
  return out;
}

std::unique_ptr<conditioning::LearningModel> parse_frequency(TextReader& in,
                                                             const conditioning::LearningConfig& learning,
                                                             const conditioning::ConditioningConfig& config,
                                                             const conditioning::Grid& grid) {
  auto model = std::make_unique<conditioning::FrequencyModel>(config, learning.frequency, grid);
  in.keying(config.keying);
  while (true) {
    const auto& words = in.next("'end'");
    if (words[0] == "end") {
      in.end(words, model->counts().size(), "CELL_COUNT");
      return model;
    }
    if (words[0] == "layer") {
      in.layer(words, config.keying);
      continue;
    }
    if (words[0] != "cell")
      in.fail("unknown line '" + std::string(words[0]) + "' (expected layer, cell or end)");
    const int layer = in.current_layer("cell");
    in.expect_words(words, 5, "cell X Y EVENTS PASSES");
    const CellIndex cell = in.cell(words, 1, grid);
    const std::int64_t events = count(in, words[3], "EVENTS", 1);
    const std::int64_t passes = count(in, words[4], "PASSES", 0);
    if (model->counts().contains({layer, grid.linear(cell)})) in.fail(twice(cell, " in this layer"));
    model->restore(layer, cell, {events, passes});
  }
}

std::string format_fremen(const conditioning::FremenModel& model) {
  std::string out = model_header(model);
  // Appended word by word: GCC 12's -Wrestrict misreads chains of string + string here.
  const auto word = [&out](const std::string& text) {
    out += ' ';
    out += text;
  };
  out += "periods";
  for (const double period : model.periods()) word(format_number(period));
  out += '\n';
  for (const auto& [linear, cell] : model.cells()) {
    out += "cell";
    word(cell_words(model.grid().from_linear(linear)));
    word(std::to_string(cell.observations));
    word(std::to_string(cell.events));
    for (std::size_t i = 0; i < model.periods().size(); ++i) {
      for (const double part : {cell.a[i].real(), cell.a[i].imag(), cell.b[i].real(), cell.b[i].imag()})
        word(format_number(part));
    }
    out += '\n';
  }
  out += "end " + std::to_string(model.cells().size()) + "\n";
  return out;
}

std::unique_ptr<conditioning::LearningModel> parse_fremen(TextReader& in,
                                                          const conditioning::LearningConfig& learning,
                                                          const conditioning::ConditioningConfig& config,
                                                          const conditioning::Grid& grid) {
  auto model = std::make_unique<conditioning::FremenModel>(config, learning.fremen, grid);
  const std::vector<double>& periods = model->periods();
  std::string wanted = "periods";
  for (const double period : periods) {
    wanted += ' ';
    wanted += format_number(period);
  }
  const auto& line = in.next("the periods line");
  if (line.empty() || line[0] != "periods") in.fail("expected the periods line '" + wanted + "'");
  bool same = line.size() == periods.size() + 1;
  for (std::size_t i = 1; same && i < line.size(); ++i)
    same = in.number<double>(line[i], "a period") == periods[i - 1];
  if (!same)
    in.fail("the memory's periods are not the scenario's (fremen.week_s): expected '" + wanted + "'");
  const std::size_t words_per_cell = 5 + 4 * periods.size();
  const std::string form = "cell X Y OBSERVATIONS EVENTS, then A_RE A_IM B_RE B_IM for each of the " +
                           std::to_string(periods.size()) + " periods";
  while (true) {
    const auto& words = in.next("'end'");
    if (words[0] == "end") {
      in.end(words, model->cells().size(), "CELL_COUNT");
      return model;
    }
    if (words[0] != "cell") in.fail("unknown line '" + std::string(words[0]) + "' (expected cell or end)");
    in.expect_words(words, words_per_cell, form.c_str());
    const CellIndex cell = in.cell(words, 1, grid);
    conditioning::FremenModel::Cell state;
    state.observations = count(in, words[3], "OBSERVATIONS", 1);
    state.events = count(in, words[4], "EVENTS", 1);
    if (state.events > state.observations) in.fail("EVENTS must be at most OBSERVATIONS");
    for (std::size_t i = 0; i < periods.size(); ++i) {
      const std::size_t w = 5 + 4 * i;
      state.a[i] = {in.number<double>(words[w], "A_RE"), in.number<double>(words[w + 1], "A_IM")};
      state.b[i] = {in.number<double>(words[w + 2], "B_RE"), in.number<double>(words[w + 3], "B_IM")};
      if (!within(state.a[i], state.events) || !within(state.b[i], state.observations)) {
        in.fail("the sums of period " + format_number(periods[i]) +
                " exceed their counts: |A| <= EVENTS and |B| <= OBSERVATIONS");
      }
    }
    if (model->cells().contains(grid.linear(cell))) in.fail(twice(cell));
    model->restore(cell, state);
  }
}

}  // namespace groundhog::io::detail
