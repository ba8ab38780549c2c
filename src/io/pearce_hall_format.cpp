#include <optional>
#include <string>

#include <groundhog/io/text_format.h>

#include "model_formats.h"

namespace groundhog::io::detail {
namespace {

using conditioning::AssociativeCue;
using conditioning::CellIndex;
using conditioning::LayerKeying;
using conditioning::PearceHallModel;

}  // namespace

std::string format_pearce_hall(const PearceHallModel& model) {
  std::string out = model_header(model);
  out += "keying " + std::string(keying_name(model.keying())) + "\n";
  std::size_t count = 0;
  for (int layer = 0; layer < model.layer_count(); ++layer) {
    const auto cues = model.sorted_cues(layer);
    if (cues.empty()) continue;
    out += layer_line(model.keying(), layer);
    for (const auto& [cell, cue] : cues) {
      out += "cue " + std::to_string(cell.x) + " " + std::to_string(cell.y) + " " + format_number(cue.v) +
             " " + format_number(cue.alpha) + "\n";
    }
    count += cues.size();
  }
  out += "end " + std::to_string(count) + "\n";
  return out;
}

std::unique_ptr<PearceHallModel> parse_pearce_hall(TextReader& in,
                                                   const conditioning::LearningConfig& learning,
                                                   const conditioning::ConditioningConfig& config,
                                                   const conditioning::Grid& grid) {
  in.keying(config.keying);
  auto model = std::make_unique<PearceHallModel>(learning.pearce_hall, config, grid);
  std::size_t read = 0;
  while (true) {
    const auto& words = in.next("'end'");
    if (words[0] == "end") {
      in.end(words, read, "CUE_COUNT");
      return model;
    }
    if (words[0] == "layer") {
      in.layer(words, config.keying);
      continue;
    }
    if (words[0] != "cue")
      in.fail("unknown line '" + std::string(words[0]) + "' (expected layer, cue or end)");
    const int layer = in.current_layer("cue");
    in.expect_words(words, 5, "cue X Y V ALPHA");
    const CellIndex cell = in.cell(words, 1, grid);
    AssociativeCue cue;
    cue.v = in.number<double>(words[3], "V");
    if (cue.v < 0.0 || cue.v > 100.0) in.fail("V must be in 0..100, not " + std::string(words[3]));
    cue.alpha = in.number<double>(words[4], "the associability");
    if (cue.alpha < 0.0 || cue.alpha > 1.0)
      in.fail("the associability must be in 0..1, not " + std::string(words[4]));
    if (model->find(layer, cell) != nullptr) {
      in.fail("cell (" + std::to_string(cell.x) + ", " + std::to_string(cell.y) +
              ") appears twice in this layer");
    }
    model->set(layer, cell, cue);
    ++read;
  }
}

}  // namespace groundhog::io::detail
