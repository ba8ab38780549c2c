#include <set>
#include <string>

#include <groundhog/io/text_format.h>

#include "model_formats.h"

namespace groundhog::io::detail {
namespace {

using conditioning::CellIndex;

}  // namespace

std::string format_decay(const conditioning::DecayModel& model) {
  std::string out = model_header(model);
  for (const auto& [linear, trace] : model.traces()) {
    out += "cell " + cell_words(model.grid().from_linear(linear)) + " " + format_number(trace.v0) + " " +
           format_number(trace.t0) + "\n";
  }
  out += "end " + std::to_string(model.traces().size()) + "\n";
  return out;
}

std::unique_ptr<conditioning::LearningModel> parse_decay(TextReader& in,
                                                         const conditioning::LearningConfig& learning,
                                                         const conditioning::ConditioningConfig& config,
                                                         const conditioning::Grid& grid) {
  auto model = std::make_unique<conditioning::DecayModel>(config, learning.decay, grid);
  std::set<std::int64_t> seen;
  while (true) {
    const auto& words = in.next("'end'");
    if (words[0] == "end") {
      in.end(words, seen.size(), "CELL_COUNT");
      return model;
    }
    if (words[0] != "cell") in.fail("unknown line '" + std::string(words[0]) + "' (expected cell or end)");
    in.expect_words(words, 5, "cell X Y V T0");
    const CellIndex cell = in.cell(words, 1, grid);
    const double v = in.number<double>(words[3], "V");
    if (!(v > config.lambda_absent && v <= config.lambda_present)) {
      in.fail("V must be above " + format_number(config.lambda_absent) + " and at most " +
              format_number(config.lambda_present) + ", not " + std::string(words[3]));
    }
    const double t0 = in.number<double>(words[4], "T0");
    if (t0 < 0.0) in.fail("T0 must be >= 0 s, not " + std::string(words[4]));
    if (!seen.insert(grid.linear(cell)).second) in.fail(twice(cell));
    model->restore(cell, {v, t0});
  }
}

std::string format_permanent(const conditioning::PermanentModel& model) {
  std::string out = model_header(model);
  for (const std::int64_t linear : model.marked())
    out += "cell " + cell_words(model.grid().from_linear(linear)) + "\n";
  out += "end " + std::to_string(model.marked().size()) + "\n";
  return out;
}

std::unique_ptr<conditioning::LearningModel> parse_permanent(TextReader& in,
                                                             const conditioning::ConditioningConfig& config,
                                                             const conditioning::Grid& grid) {
  auto model = std::make_unique<conditioning::PermanentModel>(config, grid);
  while (true) {
    const auto& words = in.next("'end'");
    if (words[0] == "end") {
      in.end(words, model->marked().size(), "CELL_COUNT");
      return model;
    }
    if (words[0] != "cell") in.fail("unknown line '" + std::string(words[0]) + "' (expected cell or end)");
    in.expect_words(words, 3, "cell X Y");
    const CellIndex cell = in.cell(words, 1, grid);
    if (!model->restore(cell)) in.fail(twice(cell));
  }
}

}  // namespace groundhog::io::detail
