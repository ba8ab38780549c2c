#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include <Eigen/Geometry>

#include <groundhog/core/input_error.h>
#include <groundhog/io/atomic_file.h>
#include <groundhog/io/strict_yaml.h>
#include <groundhog/render/v_map_frame.h>
#include <groundhog/scenario/scenario.h>

#include "reader.h"

namespace groundhog::scenario {
namespace {

using io::StrictNode;

// Applies the overrides to the tree in order, and marks what each one put there (its value, and any
// mapping it had to make) as given by it, so that a problem found there names the override.
void apply_overrides(StrictNode& root, const std::vector<Override>& overrides) {
  for (const Override& o : overrides) {
    const std::string label = o.label();
    const auto fail = [&label](const std::string& path, const std::string& problem) {
      throw InputError(label + ": " + path + ": " + problem, {label, path, false});
    };
    std::vector<std::string> keys;
    for (std::size_t start = 0;;) {
      const std::size_t dot = o.path.find('.', start);
      keys.push_back(o.path.substr(start, dot - start));
      if (keys.back().empty()) fail(o.path, "an empty key in the path");
      if (const std::size_t bracket = keys.back().find('['); bracket != std::string::npos) {
        const std::string list = o.path.substr(0, start + bracket);
        fail(o.path, "a key path cannot pick an item of a list: give the whole list, as " + list + "=[...]");
      }
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    YAML::Node value;
    try {
      value = YAML::Load(o.value);
    } catch (const YAML::ParserException& e) {
      fail(o.path, "YAML syntax error in the value: " + e.msg);
    }
    // Walk down by reset(): assigning a node writes the other into the tree rather than moving along. A
    // mapping the file leaves out is made, as many levels as the path needs, and checked like the file.
    YAML::Node parent = root.node();
    std::string walked;
    for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
      walked += (i == 0 ? "" : ".") + keys[i];
      const YAML::Node existing = static_cast<const YAML::Node&>(parent)[keys[i]];
      if (!existing.IsDefined() || existing.IsNull()) {
        parent[keys[i]] = YAML::Node(YAML::NodeType::Map);
        root.given_by(parent[keys[i]], label);
      } else if (!existing.IsMap()) {
        const std::string what = existing.IsSequence() ? "a list" : "'" + existing.Scalar() + "'";
        fail(walked, "is " + what + " in " + root.source() + ", not a mapping, so it has no key '" +
                         keys[i + 1] + "'");
      }
      parent.reset(parent[keys[i]]);
    }
    parent[keys.back()] = value;
    root.given_by(parent[keys.back()], label);
  }
}
// The tree as read, after the overrides and with absolute file paths, as YAML that this reader takes back.
std::string resolved_text(const YAML::Node& root, const std::filesystem::path& file,
                          const std::vector<Override>& overrides) {
  YAML::Emitter out;
  out.SetSeqFormat(YAML::Flow);  // points and poses on one line; lists of mappings stay valid YAML
  out << root;
  std::string header = "# " + file.filename().string() + " as this run read it";
  for (const Override& o : overrides) header += (&o == &overrides.front() ? ", with " : " ") + o.label();
  std::replace(header.begin(), header.end(), '\n', ' ');  // one comment line, whatever a value holds
  return header + "\n" + out.c_str() + "\n";
}

// "3.2 MB"
std::string megabytes(std::uintmax_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f MB", static_cast<double>(bytes) / (1 << 20));
  return text;
}

void check_size(std::uintmax_t bytes, const std::filesystem::path& file) {
  if (bytes > kMaxScenarioBytes) {
    throw InputError(file.string() + ": the file is " + megabytes(bytes) + "; a scenario is at most " +
                     megabytes(kMaxScenarioBytes) + " (its maps and recordings are files of their own)");
  }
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
  check_size(text.size(), file);
  StrictNode root = StrictNode::parse(text, file.string());
  // Before the overrides: they descend into mappings only.
  if (!root.is_map()) root.fail("a scenario must be a mapping of keys (world, robot, run, ...)");
  apply_overrides(root, overrides);
  Scenario s = detail::Reader(file).read(root);
  s.resolved = resolved_text(root.node(), file, overrides);
  return s;
}

ConfigProblem find_problem(const PictureConfig& c, int days, const sim::WorldConfig& world,
                           const conditioning::Grid& grid) {
  ConfigCheck check;
  for (std::size_t i = 0; i < c.hours.size(); ++i)
    check.in(c.hours[i], "hours[" + std::to_string(i) + "]", 0, 23);
  if (c.view) {
    const Eigen::Vector2d size = c.view->sizes();
    check.that(size.x() > 0.0 && size.y() > 0.0, &*c.view, "view", "max must lie above and right of min");
  }
  check.in(c.pixels_per_metre, "pixels_per_metre", 0.0, 1000.0)
      .in(c.time_lapse_day, "time_lapse.day", 0, days)
      .in(c.time_lapse_period, "time_lapse.every", 1.0, kSecondsPerDay)
      .in(c.time_lapse_fps, "time_lapse.fps", 0.1, 120.0);
  // The V-maps and the film's frames are drawn as render draws them: too large a picture would stop the
  // run at the end of its first day.
  if (!check.failed() && (c.vmaps_end_of_day || c.time_lapse_day > 0)) {
    const render::VMapFrame frame = render::v_map_frame(&world, nullptr, grid, c.pixels_per_metre, c.view);
    std::string problem = frame.problem();
    if (!problem.empty() && c.pixels_per_metre == 0.0 && frame.width_px >= 1.0 && frame.height_px >= 1.0) {
      // Too large at the automatic scale: say which scale would do.
      double fits = 0.0;  // the largest scale found that fits, to within 0.002 px/m
      for (double step = 64.0; step >= 0.001; step /= 2.0) {
        const double tried = fits + step;
        if (render::v_map_frame(&world, nullptr, grid, tried, c.view).problem().empty()) fits = tried;
      }
      problem = "left automatic, it draws the V-maps' " + fixed_text(frame.view.sizes().x(), 2) + " m x " +
                fixed_text(frame.view.sizes().y(), 2) + " m at " + fixed_text(frame.pixels_per_metre, 2) +
                " px/m (about " + fixed_text(render::kVMapAutoWidth, 0) +
                " px across the width, kept within " + fixed_text(render::kVMapAutoMinScale, 0) + " to " +
                fixed_text(render::kVMapAutoMaxScale, 0) + " px/m) as " + fixed_text(frame.width_px, 0) +
                " x " + fixed_text(frame.height_px, 0) + " px, beyond " +
                std::to_string(render::kMaxVMapSide) + " px a side: give it a scale of at most " +
                fixed_text(std::floor(fits * 100.0) / 100.0, 2) + " px/m, or set pictures.vmaps: none";
    }
    check.that(problem.empty(), &c.pixels_per_metre, "pixels_per_metre", problem);
  }
  return std::move(check).problem();
}

// A name is a folder's name in the outputs; longer ones are a mistake (NAME_MAX is 255 bytes).
constexpr std::size_t kMaxNameLength = 100;

std::string folder_name_problem(const std::string& name, std::string_view folder) {
  if (name.empty()) return "must not be empty";
  for (std::size_t i = 0; i < name.size();) {
    // UTF-8: a lead byte and its continuation bytes; names are written back into JSON and folder names.
    const auto byte = static_cast<unsigned char>(name[i]);
    const std::size_t length = byte < 0x80           ? 1
                               : (byte >> 5) == 0x6  ? 2
                               : (byte >> 4) == 0xE  ? 3
                               : (byte >> 3) == 0x1E ? 4
                                                     : 0;
    bool valid = length != 0 && i + length <= name.size();
    for (std::size_t k = 1; valid && k < length; ++k)
      valid = (static_cast<unsigned char>(name[i + k]) & 0xC0) == 0x80;
    if (!valid) return "must be valid UTF-8 text";
    i += length;
  }
  const bool safe = std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.';
  });
  if (!safe || name == "." || name == "..") {
    return "must be one folder name of letters, digits, '_', '-' and '.' (it names " + std::string(folder) +
           "), not '" + name + "'";
  }
  if (name.size() > kMaxNameLength)
    return "must be at most " + std::to_string(kMaxNameLength) + " characters, not " +
           std::to_string(name.size());
  return "";
}

Scenario load_scenario(const std::filesystem::path& file, const std::vector<Override>& overrides) {
  // Before reading it: a huge file would take its size many times over in the tree. What is not a regular
  // file has no size here; read_file refuses it.
  std::error_code error;
  const std::uintmax_t bytes = std::filesystem::file_size(file, error);
  if (!error) check_size(bytes, file);
  return parse_scenario(io::read_file(file), file, overrides);
}

}  // namespace groundhog::scenario
