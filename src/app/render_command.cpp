#include "render_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <groundhog/conditioning/rescorla_wagner_model.h>
#include <groundhog/core/input_error.h>
#include <groundhog/io/atomic_file.h>
#include <groundhog/io/memory_file.h>
#include <groundhog/io/model_file.h>
#include <groundhog/render/png.h>
#include <groundhog/render/v_map.h>
#include <groundhog/scenario/scenario.h>

#include "run_command.h"

namespace groundhog::app {

std::unique_ptr<conditioning::LearningModel> load_any_memory(const std::string& path,
                                                             mission::RunConfig run) {
  const std::string text = io::read_file(path);
  run.learning.model = io::model_in(text, path);
  if (run.learning.model != conditioning::ModelKind::kRescorlaWagner) return model_of_memory(text, path, run);
  conditioning::Memory memory = io::parse_memory(text, path);
  const std::string mismatch = conditioning::find_mismatch(memory, run.grid, std::nullopt);
  if (!mismatch.empty()) throw InputError(path + ": " + mismatch);
  conditioning::ConditioningConfig as_kept = run.conditioning;
  as_kept.keying = memory.keying();
  return std::make_unique<conditioning::RescorlaWagnerModel>(as_kept, std::move(memory));
}

int render_memory(const RenderOptions& options) {
  const scenario::Scenario s = scenario::load_scenario(options.scenario);
  const std::unique_ptr<conditioning::LearningModel> model = load_any_memory(options.memory, s.run);
  // The maps to draw: those of the hours asked for (each weekday's, when the model tells weekdays apart),
  // else every hour's that has any V.
  const bool by_weekday = model->cost_map(WeekTime{}).weekday.has_value();
  std::vector<conditioning::CostMap> maps;
  for (int d = 0; d < (by_weekday ? kWeekdayCount : 1); ++d) {
    for (int hour = 0; hour < kHoursPerDay; ++hour) {
      const bool asked = std::find(options.hours.begin(), options.hours.end(), hour) != options.hours.end();
      conditioning::CostMap map = model->cost_map({d, static_cast<Weekday>(d), hour * kSecondsPerHour});
      if (options.hours.empty() ? !map.empty() : asked) maps.push_back(std::move(map));
    }
  }

  std::error_code error;
  std::filesystem::create_directories(options.out, error);
  if (error) throw InputError("--out " + options.out + ": cannot create the folder: " + error.message());
  render::VMapStyle style;
  style.pixels_per_metre = options.pixels_per_metre;
  style.view = s.pictures.view;
  for (conditioning::CostMap& map : maps) {
    char name[48];
    if (map.weekday) {
      std::snprintf(name, sizeof name, "vmap_%s_h%02d.png", std::string(weekday_name(*map.weekday)).c_str(),
                    map.hour);
    } else {
      std::snprintf(name, sizeof name, "vmap_h%02d.png", map.hour);
    }
    render::VMapScene scene(std::move(map));
    scene.world = &s.run.sim.world;
    scene.conditioning = s.run.conditioning;
    scene.scenario_name = s.name;
    scene.day = -1;
    const std::filesystem::path path = std::filesystem::path(options.out) / name;
    io::write_file_atomically(path, render::encode_png(render::render_v_map(scene, style).image));
    std::printf("%s\n", path.string().c_str());
  }
  if (maps.empty())
    std::printf("no layer to draw: the memory holds no V%s\n",
                options.hours.empty() ? "" : " at those hours");
  return 0;
}

namespace {

std::string hhmm(double seconds) {
  char text[24];
  const int minutes = static_cast<int>(std::lround(seconds / 60.0));
  std::snprintf(text, sizeof text, "%02d:%02d", minutes / 60, minutes % 60);
  return text;
}

// "Tue, Thu 08:00-12:00, weeks 1, 2, days 3-9"; "always" for a window always open.
std::string window_text(const CalendarWindow& w) {
  std::string text;
  int open_days = 0;
  for (int d = 0; d < kWeekdayCount; ++d) open_days += w.weekdays[d] ? 1 : 0;
  if (open_days == 0) return "never";
  if (open_days < kWeekdayCount) {
    for (int d = 0; d < kWeekdayCount; ++d) {
      if (!w.weekdays[d]) continue;
      if (!text.empty()) text += ", ";
      text += weekday_name(static_cast<Weekday>(d));
    }
  }
  if (w.from > 0.0 || w.to < kSecondsPerDay) {
    if (!text.empty()) text += ' ';
    text += hhmm(w.from) + "-" + hhmm(w.to);
  }
  if (!w.weeks.empty()) {
    text += text.empty() ? "weeks " : ", weeks ";
    for (std::size_t k = 0; k < w.weeks.size(); ++k) text += (k > 0 ? ", " : "") + std::to_string(w.weeks[k]);
  }
  if (w.first_day > 1 || w.last_day < kMaxCalendarDay) {
    const bool one = w.last_day == w.first_day;
    text += text.empty() ? "" : ", ";
    text += one ? "day " : "days ";
    text += std::to_string(w.first_day);
    if (!one) {
      text += '-';
      if (w.last_day < kMaxCalendarDay) text += std::to_string(w.last_day);
    }
  }
  return text.empty() ? "always" : text;
}

std::string named(const std::string& name, const char* kind, std::size_t k) {
  return name.empty() ? std::string(kind) + "[" + std::to_string(k) + "]" : name;
}

}  // namespace

int render_preview(const RenderOptions& options) {
  // One picture, written as PNG: a folder or another format's name would be a surprise, found too late.
  const std::filesystem::path out = options.out;
  if (!out.has_filename() || std::filesystem::is_directory(out))
    throw InputError("--out " + options.out + ": a folder; the preview is one picture: give FILE.png");
  if (out.extension() != ".png")
    throw InputError("--out " + options.out + ": the preview is a PNG picture: give a name ending in .png");
  const scenario::Scenario s = scenario::load_scenario(options.preview);
  const sim::WorldConfig& world = s.run.sim.world;
  std::vector<sim::BoxState> boxes;
  std::vector<render::MapLabel> labels;
  std::vector<std::vector<Eigen::Vector2d>> routes;
  for (const auto& [name, pose] : s.places) labels.push_back({pose.p_W, name});
  for (std::size_t b = 0; b < world.boxes.size(); ++b) {
    const sim::BoxConfig& box = world.boxes[b];
    for (std::size_t k = 0; k < box.placements.size(); ++k) {
      if (!box.placements[k]) continue;
      boxes.push_back({static_cast<int>(b), *box.placements[k], box.size});
      std::string text = named(box.name, "boxes", b);
      if (box.placements.size() > 1) text += " (placement " + std::to_string(k + 1) + ")";
      labels.push_back({box.placements[k]->p_W, text + ": " + window_text(box.window)});
    }
  }
  for (std::size_t h = 0; h < world.hazards.size(); ++h) {
    const sim::HazardConfig& hazard = world.hazards[h];
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& p : hazard.polygon) centre += p;
    centre /= static_cast<double>(std::max<std::size_t>(hazard.polygon.size(), 1));
    labels.push_back({centre, named(hazard.name, "hazards", h) + ": " + window_text(hazard.window)});
  }
  for (std::size_t c = 0; c < world.crowd_flows.size(); ++c) {
    const sim::CrowdFlowConfig& crowd = world.crowd_flows[c];
    routes.push_back(crowd.route);
    labels.push_back({crowd.route.front(),
                      named(crowd.name, "crowd_flows", c) + ": " + window_text(sim::arrival_window(crowd))});
  }
  for (std::size_t r = 0; r < world.crowd_replays.size(); ++r) {
    const sim::CrowdReplayConfig& replay = world.crowd_replays[r];
    labels.push_back({replay.offset, named(replay.name, "crowd_replays", r) +
                                         " (recorded crowd): " + window_text(replay.window)});
  }
  conditioning::CostMap nothing{
      s.run.grid, {}, 0, {}, "before anything runs: places, calendar objects, hazards"};
  render::VMapScene scene(std::move(nothing));
  scene.world = &world;
  scene.boxes = boxes;
  scene.routes = routes;
  scene.labels = labels;
  scene.robot = s.run.sim.robot.start;
  scene.robot_radius = s.run.sim.robot.radius;
  scene.conditioning = s.run.conditioning;
  scene.scenario_name = s.name;
  scene.title = s.name + " - preview";
  scene.day = -1;
  scene.preview = true;
  render::VMapStyle style;
  style.pixels_per_metre = options.pixels_per_metre;
  style.view = s.pictures.view;
  if (out.has_parent_path()) {
    std::error_code error;
    std::filesystem::create_directories(out.parent_path(), error);
    if (error) throw InputError("--out " + options.out + ": cannot create its folder: " + error.message());
  }
  io::write_file_atomically(out, render::encode_png(render::render_v_map(scene, style).image));
  std::printf("%s\n", out.string().c_str());
  return 0;
}

}  // namespace groundhog::app
