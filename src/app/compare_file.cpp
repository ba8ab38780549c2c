#include "compare_file.h"

#include <algorithm>
#include <set>

#include <groundhog/conditioning/learning_model.h>
#include <groundhog/core/input_error.h>
#include <groundhog/io/atomic_file.h>
#include <groundhog/io/strict_yaml.h>
#include <groundhog/scenario/scenario.h>

namespace groundhog::app {
namespace {

using io::StrictNode;

// A comparison of more runs than this is a sweep for a cluster (docs/evaluation.md).
constexpr std::size_t kMaxRuns = 100'000;
constexpr std::int64_t kMaxSeedCount = 10'000;

std::vector<std::string> overrides(const StrictNode& node) {
  std::vector<std::string> out;
  for (const StrictNode& item : node.items()) {
    std::string text = item.as_string();
    try {
      scenario::parse_override(text);
    } catch (const InputError& e) {
      item.fail(e.what());
    }
    out.push_back(std::move(text));
  }
  return out;
}

CompareModel read_model(const StrictNode& node) {
  CompareModel m;
  if (node.is_scalar()) {
    m.model = node.as_string();
    m.label = m.model;
  } else {
    m.model = node["model"].as_string();
    m.label = node.get("name", m.model);
    if (auto set = node.optional("set")) m.set = overrides(*set);
    node.finish();
  }
  if (!conditioning::parse_model_name(m.model)) {
    std::string known;
    for (conditioning::ModelKind kind : conditioning::kAllModelKinds)
      known += std::string(known.empty() ? "" : ", ") + std::string(conditioning::model_name(kind));
    node.fail("unknown learning model '" + m.model + "' (known: " + known + ")");
  }
  if (const std::string problem = scenario::folder_name_problem(m.label); !problem.empty())
    node.fail("a model's name " + problem);
  return m;
}

std::vector<std::uint64_t> read_seeds(const StrictNode& node) {
  std::vector<std::uint64_t> seeds;
  if (node.is_map()) {
    const std::int64_t first = node["first"].as_int(0, INT64_MAX);
    const std::int64_t count = node["count"].as_int(1, kMaxSeedCount);
    if (first > INT64_MAX - count) node["count"].fail("runs past the largest seed");
    for (std::int64_t k = 0; k < count; ++k) seeds.push_back(static_cast<std::uint64_t>(first + k));
    node.finish();
  } else {
    for (const StrictNode& item : node.items(1, kMaxSeedCount)) {
      const auto seed = static_cast<std::uint64_t>(item.as_int(0, INT64_MAX));
      if (std::find(seeds.begin(), seeds.end(), seed) != seeds.end())
        item.fail("seed " + std::to_string(seed) + " is given twice");
      seeds.push_back(seed);
    }
  }
  return seeds;
}

}  // namespace

CompareSpec load_compare(const std::filesystem::path& file) {
  const StrictNode root = StrictNode::parse(io::read_file(file), file.string());
  if (!root.is_map()) root.fail("must be a mapping of name, scenarios, models, seeds, set and baseline");
  CompareSpec spec;
  spec.file = file;
  spec.name = root.get("name", file.stem().string());
  if (const std::string problem = scenario::folder_name_problem(spec.name); !problem.empty())
    root["name"].fail(problem);
  for (const StrictNode& item : root["scenarios"].items(1, kMaxRuns)) {
    CompareScenario& scenario = spec.scenarios.emplace_back();
    scenario.where = item.where();
    if (item.is_scalar()) {
      scenario.file = item.as_string();
    } else {
      scenario.file = item["file"].as_string();
      if (auto set = item.optional("set")) scenario.set = overrides(*set);
      if (auto seeds = item.optional("seeds")) scenario.seeds = read_seeds(*seeds);
      item.finish();
    }
  }
  std::set<std::string> labels;
  for (const StrictNode& item : root["models"].items(1, kMaxRuns)) {
    CompareModel m = read_model(item);
    if (!labels.insert(m.label).second)
      item.fail("the model name '" + m.label + "' is given twice (name each variant with `name`)");
    spec.models.push_back(std::move(m));
  }
  const StrictNode seeds = root["seeds"];
  spec.seeds = read_seeds(seeds);
  if (auto set = root.optional("set")) spec.set = overrides(*set);
  spec.baseline = spec.models.front().label;
  if (auto baseline = root.optional("baseline")) {
    spec.baseline = baseline->as_string();
    if (!labels.count(spec.baseline)) baseline->fail("names no model of `models`: '" + spec.baseline + "'");
  }
  std::size_t count = 0;
  for (const CompareScenario& scenario : spec.scenarios)
    count += spec.models.size() * (scenario.seeds.empty() ? spec.seeds.size() : scenario.seeds.size());
  if (count > kMaxRuns)
    seeds.fail("too many runs: more than " + std::to_string(kMaxRuns) + " scenarios x models x seeds");
  root.finish();
  return spec;
}

}  // namespace groundhog::app
