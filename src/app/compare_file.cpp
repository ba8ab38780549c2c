#include "compare_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string_view>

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
constexpr std::string_view kModelFolder = "its runs' folders runs/<scenario>/<name>";

OverrideSite site_of(const StrictNode& node) { return {node.where(), node.path(), node.line()}; }

// Whose `set` a list of overrides is: the file's or a scenario's, or a model's.
enum class SetOf { kScenarios, kModel };

// Refuses an override of what the file gives by sections of its own, `where` the key is given: the runs
// would not be what the file says (the seed is the run's; the model, and a model's scenario name, make
// the folders the runs are in).
void refuse_own_keys(const std::string& key, const StrictNode& node, const std::string& where, SetOf set) {
  if (key == "seed") node.fail("the seeds are given by `seeds`, not by " + where);
  if (key == "learning.model") node.fail("the models are given by `models`, not by " + where);
  if (key == "name" && set == SetOf::kModel)
    node.fail(
        "a scenario's name is given in its entry's `set` (scenarios: [{file: ..., set: [name=...]}]), "
        "not by " +
        where + ": each model's runs are in the folder of the scenario's name");
}

// The overrides of a `set`, each with where it is given.
std::vector<GivenOverride> overrides(const StrictNode& node, SetOf set) {
  std::vector<GivenOverride> out;
  for (const StrictNode& item : node.items()) {
    std::string text = item.as_string();
    scenario::Override override;
    try {
      override = scenario::parse_override(text);
    } catch (const InputError& e) {
      item.fail(e.what());
    }
    refuse_own_keys(override.path, item, set == SetOf::kModel ? "a model's `set`" : "a `set`", set);
    out.push_back({std::move(text), site_of(item)});
  }
  return out;
}

CompareModel read_model(const StrictNode& node) {
  CompareModel m;
  m.where = node.where();
  if (node.is_scalar()) {
    m.model = node.as_string();
    m.label = m.model;
  } else {
    m.model = node["model"].as_string();
    m.label = node.get("name", m.model);
    if (auto set = node.optional("set")) m.set = overrides(*set, SetOf::kModel);
    node.finish();
  }
  if (!conditioning::parse_model_name(m.model)) {
    std::string known;
    for (conditioning::ModelKind kind : conditioning::kAllModelKinds)
      known += std::string(known.empty() ? "" : ", ") + std::string(conditioning::model_name(kind));
    node.fail("unknown learning model '" + m.model + "' (known: " + known + ")");
  }
  if (const std::string problem = scenario::folder_name_problem(m.label, kModelFolder); !problem.empty())
    (node.is_map() && node.has("name") ? node["name"] : node).fail("a model's name " + problem);
  return m;
}

std::vector<std::uint64_t> read_seeds(const StrictNode& node) {
  std::vector<std::uint64_t> seeds;
  if (node.is_map()) {
    const std::int64_t first = node["first"].as_int(0, scenario::kMaxSeed);
    const std::int64_t count = node["count"].as_int(1, kMaxSeedCount);
    if (first > scenario::kMaxSeed - count) node["count"].fail("runs past the largest seed");
    for (std::int64_t k = 0; k < count; ++k) seeds.push_back(static_cast<std::uint64_t>(first + k));
    node.finish();
  } else {
    for (const StrictNode& item : node.items(1, kMaxSeedCount)) {
      const auto seed = static_cast<std::uint64_t>(item.as_int(0, scenario::kMaxSeed));
      if (std::find(seeds.begin(), seeds.end(), seed) != seeds.end())
        item.fail("seed " + std::to_string(seed) + " is given twice");
      seeds.push_back(seed);
    }
  }
  return seeds;
}

// A number of a range, as short as it can be written: 0.1 + 2 x 0.1 is "0.3", not "0.30000000000000004".
std::string range_value(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", v == 0.0 ? 0.0 : v);
  return text;
}

// Two texts of one number (0.5 and 0.50, 1 and 1e0) would make two variants of the same runs.
bool same_number(const std::string& a, const std::string& b) {
  const auto number = [](const std::string& text) -> std::optional<double> {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size()) return std::nullopt;
    return v;
  };
  const auto x = number(a);
  const auto y = number(b);
  return x && y && *x == *y;
}

GridAxis read_axis(const StrictNode& node, CompareSpec& spec) {
  GridAxis axis;
  axis.key = node["key"].as_string();
  refuse_own_keys(axis.key, node["key"], "the grid", SetOf::kModel);
  spec.key_given_at.emplace(axis.key, node["key"].where());
  std::vector<StrictNode> given;  // where each value is
  if (auto values = node.optional("values")) {
    if (node.has("range")) node.fail_key("range", "give `values` or `range`, not both");
    for (const StrictNode& item : values->items(1, kMaxRuns)) {
      if (!item.is_scalar()) item.fail("must be a value, as --set takes it");
      axis.values.push_back(item.as_string());
      given.push_back(item);
    }
  } else if (!node.has("range")) {
    node.finish();  // names a misspelt key
    node.fail("needs `values` (a list) or `range` ({from, to, step})");
  } else {
    const StrictNode range = node["range"];
    const double from = range["from"].as_double();
    const double to = range["to"].as_double();
    const double step = range["step"].as_positive();
    range.finish();
    if (to < from) range["to"].fail("is below `from`");
    // Inclusive of `to` within rounding: 0 to 1 by 0.1 has 11 values.
    const double count = std::floor((to - from) / step * (1 + 1e-12) + 1e-9) + 1;
    if (count > static_cast<double>(kMaxRuns))
      range["step"].fail("makes more than " + std::to_string(kMaxRuns) + " values");
    for (int k = 0; k < static_cast<int>(count); ++k) {
      axis.values.push_back(range_value(from + k * step));
      given.push_back(range);
    }
  }
  for (std::size_t v = 0; v < axis.values.size(); ++v) {
    for (std::size_t w = 0; w < v; ++w) {
      if (axis.values[w] == axis.values[v] || same_number(axis.values[w], axis.values[v]))
        given[v].fail("is the value '" + axis.values[w] + "' again: each point of the grid once");
    }
    const std::string text = axis.key + "=" + axis.values[v];
    try {
      scenario::parse_override(text);
    } catch (const InputError& e) {
      node["key"].fail(e.what());
    }
    axis.given.push_back(site_of(given[v]));
  }
  node.finish();
  return axis;
}

// The part of a variant's name one axis gives: its key's last part (or the whole key when two axes end
// alike) and the value, in the letters a folder name may hold.
std::string axis_label(const std::vector<GridAxis>& grid, std::size_t a, const std::string& value) {
  const auto last = [](const std::string& key) { return key.substr(key.rfind('.') + 1); };
  std::string key = last(grid[a].key);
  for (std::size_t b = 0; b < grid.size(); ++b)
    if (b != a && last(grid[b].key) == key) key = grid[a].key;
  std::string label = key + "-" + value;
  for (char& c : label) {
    const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '_' || c == '-' || c == '.';
    if (!safe) c = '_';
  }
  return label;
}

// Every model at every point of the grid, the last axis varying fastest.
std::vector<CompareModel> expand(const std::vector<CompareModel>& models, const std::vector<GridAxis>& grid) {
  std::vector<CompareModel> out;
  for (const CompareModel& model : models) {
    std::vector<std::size_t> at(grid.size(), 0);
    while (true) {
      CompareModel variant = model;
      for (std::size_t a = 0; a < grid.size(); ++a) {
        variant.label += '_';
        variant.label += axis_label(grid, a, grid[a].values[at[a]]);
        variant.set.push_back({grid[a].key + "=" + grid[a].values[at[a]], grid[a].given[at[a]]});
      }
      out.push_back(std::move(variant));
      std::size_t a = grid.size();
      while (a > 0 && ++at[a - 1] == grid[a - 1].values.size()) at[--a] = 0;
      if (a == 0) break;
      if (out.size() > kMaxRuns) break;
    }
  }
  return out;
}

SlurmSpec read_slurm(const StrictNode& node) {
  SlurmSpec slurm;
  if (auto limit = node.optional("limit")) slurm.limit = static_cast<int>(limit->as_int(1, 100'000));
  if (auto time = node.optional("time_minutes"))
    slurm.time_minutes = static_cast<int>(time->as_int(1, 525'600));
  if (auto memory = node.optional("memory_mib"))
    slurm.memory_mib = static_cast<int>(memory->as_int(1, 1 << 24));
  if (auto sbatch = node.optional("sbatch")) {
    // What the scripts write that a line of the file's would contradict, and where the file gives it;
    // sbatch takes any unambiguous abbreviation of a long option, so those are refused too.
    struct Owned {
      std::string_view name;
      std::string_view given;
    };
    static constexpr Owned kOwned[] = {{"array", "the sweep writes it itself"},
                                       {"output", "the sweep writes it itself"},
                                       {"error", "the sweep writes it itself"},
                                       {"dependency", "the sweep writes it itself"},
                                       {"time", "give `time_minutes`"},
                                       {"mem", "give `memory_mib`"},
                                       {"mem-per-cpu", "give `memory_mib`, which is --mem"},
                                       {"mem-per-gpu", "give `memory_mib`, which is --mem"}};
    for (const StrictNode& item : sbatch->items()) {
      std::string option = item.as_string();
      if (option.rfind("--", 0) != 0 || option.size() < 3 || option[2] == '=' ||
          option.find_first_of(" \t\n\r") != std::string::npos)
        item.fail("must be one sbatch option in its long form, without spaces, as `--partition=short`");
      const std::string_view name = std::string_view(option).substr(2, option.find('=') - 2);
      for (const Owned& owned : kOwned) {
        if (owned.name.substr(0, name.size()) == name) {
          item.fail((name == owned.name ? "is --" : "could abbreviate --") + std::string(owned.name) + ": " +
                    std::string(owned.given));
        }
      }
      slurm.sbatch.push_back(std::move(option));
    }
  }
  node.finish();
  return slurm;
}

// A key the grid varies that a `set` gives too: the grid's values would replace it on every run.
void refuse_set_and_grid(const CompareSpec& spec, const std::vector<CompareModel>& models) {
  std::vector<const GivenOverride*> sets;
  const auto add = [&](const std::vector<GivenOverride>& set) {
    for (const GivenOverride& o : set) sets.push_back(&o);
  };
  add(spec.set);
  for (const CompareScenario& s : spec.scenarios) add(s.set);
  for (const CompareModel& m : models) add(m.set);
  for (const GridAxis& axis : spec.grid) {
    for (const GivenOverride* o : sets) {
      if (scenario::parse_override(o->text).path != axis.key) continue;
      throw InputError(spec.key_given_at.at(axis.key) + ": is also given by " + o->site.key + " on line " +
                       std::to_string(o->site.line) + " (" + o->text +
                       "): the grid's values would replace it on every run; give the key in one place");
    }
  }
}

}  // namespace

CompareSpec load_compare(const std::filesystem::path& file) {
  const StrictNode root = StrictNode::parse(io::read_file(file), file.string());
  if (!root.is_map())
    root.fail("must be a mapping of name, scenarios, models, grid, seeds, set, baseline and slurm");
  CompareSpec spec;
  spec.file = file;
  spec.name = root.get("name", file.stem().string());
  if (const std::string problem =
          scenario::folder_name_problem(spec.name, "the folder out/<name> by default");
      !problem.empty())
    root["name"].fail(problem);
  for (const StrictNode& item : root["scenarios"].items(1, kMaxRuns)) {
    CompareScenario& scenario = spec.scenarios.emplace_back();
    scenario.where = item.where();
    if (item.is_scalar()) {
      scenario.file = item.as_string();
    } else {
      scenario.file = item["file"].as_string();
      if (auto set = item.optional("set")) scenario.set = overrides(*set, SetOf::kScenarios);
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
  std::vector<CompareModel> models_as_given;
  if (auto grid = root.optional("grid")) {
    std::size_t points = 1;
    for (const StrictNode& item : grid->items(1, 16)) {
      spec.grid.push_back(read_axis(item, spec));
      for (std::size_t a = 0; a + 1 < spec.grid.size(); ++a)
        if (spec.grid[a].key == spec.grid.back().key)
          item["key"].fail("is the key of an axis before: one axis a key");
      points *= spec.grid.back().values.size();
      if (points * spec.models.size() > kMaxRuns)
        item.fail("makes more than " + std::to_string(kMaxRuns) + " variants");
    }
    models_as_given = spec.models;
    spec.models = expand(spec.models, spec.grid);
    labels.clear();
    for (const CompareModel& m : spec.models) {
      if (!labels.insert(m.label).second)
        grid->fail("two points of the grid are both named '" + m.label +
                   "': their values differ only in characters a folder name cannot hold; write them apart");
      if (const std::string problem = scenario::folder_name_problem(m.label, kModelFolder); !problem.empty())
        grid->fail("a variant's name " + problem);
    }
  }
  if (auto slurm = root.optional("slurm")) spec.slurm = read_slurm(*slurm);
  const StrictNode seeds = root["seeds"];
  spec.seeds = read_seeds(seeds);
  if (auto set = root.optional("set")) spec.set = overrides(*set, SetOf::kScenarios);
  refuse_set_and_grid(spec, models_as_given);
  spec.baseline = spec.models.front().label;
  if (auto baseline = root.optional("baseline")) {
    spec.baseline = baseline->as_string();
    if (!labels.count(spec.baseline)) {
      std::string known;
      for (const CompareModel& m : spec.models) known += (known.empty() ? "" : ", ") + m.label;
      baseline->fail("names no model of `models`" + std::string(spec.grid.empty() ? "" : " and the grid") +
                     ": '" + spec.baseline + "' (known: " + known + ")");
    }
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
