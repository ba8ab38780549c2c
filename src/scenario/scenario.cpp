#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include <Eigen/Geometry>

#include <groundhog/core/input_error.h>
#include <groundhog/io/atomic_file.h>
#include <groundhog/io/strict_yaml.h>
#include <groundhog/scenario/scenario.h>

#include "reader.h"

namespace groundhog::scenario {
namespace {

using io::StrictNode;

YAML::Node apply_overrides(YAML::Node root, const std::vector<Override>& overrides,
                           const std::string& source) {
  for (const Override& o : overrides) {
    YAML::Node value;
    try {
      value = YAML::Load(o.value);
    } catch (const YAML::ParserException& e) {
      throw InputError("--set " + o.path + "=" + o.value + ": YAML syntax error: " + e.msg);
    }
    std::vector<std::string> keys;
    std::size_t start = 0;
    while (true) {
      const std::size_t dot = o.path.find('.', start);
      keys.push_back(o.path.substr(start, dot - start));
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    // Walk down with copies of the handles: assigning through operator[] would rebind, not descend. A
    // section the file leaves out is made, so that --set conditioning.beta.danger=0.5 works without one.
    std::vector<YAML::Node> chain = {root};
    for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
      if (keys[i].empty()) throw InputError("--set " + o.path + ": empty key in the path");
      YAML::Node parent = chain.back();
      const YAML::Node existing = parent[keys[i]];
      if (!existing.IsDefined() || existing.IsNull()) {
        parent[keys[i]] = YAML::Node(YAML::NodeType::Map);
      } else if (!existing.IsMap()) {
        throw InputError("--set " + o.path + ": '" + keys[i] + "' is not a mapping in " + source);
      }
      chain.push_back(parent[keys[i]]);
    }
    if (keys.back().empty()) throw InputError("--set " + o.path + ": empty key in the path");
    YAML::Node parent = chain.back();
    parent[keys.back()] = value;
  }
  return root;
}

// The tree as read, after the overrides and with absolute file paths, as YAML that this reader takes back.
std::string resolved_text(const YAML::Node& root, const std::filesystem::path& file,
                          const std::vector<Override>& overrides) {
  YAML::Emitter out;
  out.SetSeqFormat(YAML::Flow);  // points and poses on one line; lists of mappings stay valid YAML
  out << root;
  std::string header = "# " + file.filename().string() + " as this run read it";
  for (const Override& o : overrides)
    header += (&o == &overrides.front() ? ", with --set " : " --set ") + o.path + "=" + o.value;
  std::replace(header.begin(), header.end(), '\n', ' ');  // one comment line, whatever a value holds
  return header + "\n" + out.c_str() + "\n";
}

}  // namespace

Override parse_override(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set " + text +
                     ": expected KEY=VALUE, with KEY a dotted path such as conditioning.enabled");
  }
  return {text.substr(0, eq), text.substr(eq + 1)};
}

Scenario parse_scenario(const std::string& text, const std::filesystem::path& file,
                        const std::vector<Override>& overrides) {
  StrictNode root = StrictNode::parse(text, file.string());
  if (!overrides.empty()) {
    root = StrictNode(apply_overrides(root.node(), overrides, file.string()), "",
                      std::make_shared<const std::string>(file.string()));
  }
  if (!root.is_map()) root.fail("a scenario must be a mapping of keys (world, robot, run, ...)");
  Scenario s = detail::Reader(file).read(root);
  s.resolved = resolved_text(root.node(), file, overrides);
  return s;
}

ConfigProblem find_problem(const PictureConfig& c, int days) {
  ConfigCheck check;
  for (std::size_t i = 0; i < c.hours.size(); ++i)
    check.in(c.hours[i], "hours[" + std::to_string(i) + "]", 0, 23);
  if (c.view) {
    const Eigen::Vector2d size = c.view->sizes();
    check.that(size.x() > 0.0 && size.y() > 0.0, &*c.view, "view", "max must lie above and right of min");
  }
  return std::move(check.in(c.pixels_per_metre, "pixels_per_metre", 0.0, 1000.0)
                       .in(c.time_lapse_day, "time_lapse.day", 0, days)
                       .in(c.time_lapse_period, "time_lapse.every", 1.0, kSecondsPerDay)
                       .in(c.time_lapse_fps, "time_lapse.fps", 0.1, 120.0))
      .problem();
}

Scenario load_scenario(const std::filesystem::path& file, const std::vector<Override>& overrides) {
  return parse_scenario(io::read_file(file), file, overrides);
}

}  // namespace groundhog::scenario
