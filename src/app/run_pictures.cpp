#include "run_pictures.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include <groundhog/core/input_error.h>
#include <groundhog/io/atomic_file.h>
#include <groundhog/io/text_format.h>
#include <groundhog/render/png.h>
#include <groundhog/render/v_map.h>

namespace groundhog::app {
namespace {

using Clock = std::chrono::steady_clock;

// Adds the wall time of a scope to a total.
class Stopwatch {
 public:
  explicit Stopwatch(double& total) : total_(total), start_(Clock::now()) {}
  ~Stopwatch() { total_ += std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  double& total_;
  Clock::time_point start_;
};

render::DayRow to_row(const mission::DayStats& d) {
  return {d.day, d.weekday, d.bumps, d.dangers, d.errands_ok, d.errands};
}

}  // namespace

RunPictures::RunPictures(const std::filesystem::path& folder, const scenario::Scenario& scenario,
                         const mission::WeekdayRunner& runner)
    : folder_(folder), scenario_(scenario), runner_(runner), calendar_(scenario.run.calendar()) {
  if (scenario.pictures.vmaps_end_of_day) std::filesystem::create_directories(folder / "vmaps");
}

// Marked where the conditioning put it, in the hour of the tick that did: the layer it raised.
void RunPictures::on_event(const mission::PlacedEvent& e) {
  events_[e.tick.hour()].push_back({e.event.type, e.placed.position});
}

void RunPictures::on_progress(double t, const mission::DayStats& today) {
  if (today.day != day_) {
    for (auto& points : trail_) points.clear();
    last_pose_.fill(std::nullopt);
    day_ = today.day;
  }
  const WeekTime now = calendar_.at(t);
  std::vector<Eigen::Vector2d>& trail = trail_[now.hour()];
  const Pose2 pose = runner_.simulation().true_pose();
  if (trail.empty() || (trail.back() - pose.p_W).norm() > 0.02) trail.push_back(pose.p_W);
  last_pose_[now.hour()] = pose;
  if (scenario_.pictures.time_lapse_day == now.day + 1) film(t);
}

render::VMapPicture RunPictures::draw(int layer, std::int64_t day, Weekday weekday,
                                      std::span<const sim::BoxState> boxes,
                                      std::span<const sim::PersonState> people, const Pose2& robot,
                                      int hour) const {
  render::VMapScene scene(runner_.memory(), layer);
  scene.world = &scenario_.run.sim.world;
  scene.boxes = boxes;
  scene.people = people;
  scene.robot = robot;
  scene.trail = trail_[hour];
  scene.events = events_[hour];
  scene.conditioning = scenario_.run.conditioning;
  scene.scenario_name = scenario_.name;
  scene.day = day;
  scene.weekday = weekday;
  render::VMapStyle style;
  style.pixels_per_metre = scenario_.pictures.pixels_per_metre;
  return render::render_v_map(scene, style);
}

void RunPictures::film(double t) {
  if (video_failed_ || t < next_frame_) return;
  const Stopwatch watch(seconds_);
  const sim::Simulation& sim = runner_.simulation();
  const std::vector<sim::BoxState> boxes = sim.world().boxes();
  const WeekTime now = calendar_.at(t);
  const render::VMapPicture picture = draw(runner_.memory().layer_of(now), now.day, now.weekday, boxes,
                                           sim.world().people(), sim.true_pose(), now.hour());
  if (!video_.is_open()) {
    const std::filesystem::path path = folder_ / ("day" + std::to_string(now.day + 1) + ".mp4");
    if (!video_.open(path, picture.image.width, picture.image.height, scenario_.pictures.time_lapse_fps)) {
      std::fprintf(stderr, "groundhog: warning: this OpenCV cannot write %s; no time-lapse\n",
                   path.string().c_str());
      video_failed_ = true;
      return;
    }
  }
  video_.append(picture.image);
  next_frame_ = t + scenario_.pictures.time_lapse_period;
}

void RunPictures::on_day_end(const mission::DayStats& day) {
  if (video_.is_open()) video_.close();
  if (scenario_.pictures.vmaps_end_of_day) {
    const Stopwatch watch(seconds_);
    const conditioning::Memory& memory = runner_.memory();
    for (int hour = 0; hour < kHoursPerDay; ++hour) {
      const bool named = std::find(scenario_.pictures.hours.begin(), scenario_.pictures.hours.end(), hour) !=
                         scenario_.pictures.hours.end();
      const bool wanted = scenario_.pictures.hours.empty()
                              ? memory.cell_count(memory.layer_of(day.weekday, hour)) > 0
                              : named;
      if (wanted) draw_hour(day, hour);
    }
  }
  for (auto& events : events_) events.clear();
}

void RunPictures::draw_hour(const mission::DayStats& day, int hour) {
  const conditioning::Memory& memory = runner_.memory();
  const sim::World& world = runner_.simulation().world();
  // The boxes there during that hour of that day.
  const WeekTime middle{day.day, day.weekday, (hour + 0.5) * kSecondsPerHour};
  std::vector<sim::BoxState> boxes;
  for (std::size_t i = 0; i < scenario_.run.sim.world.boxes.size(); ++i) {
    const sim::BoxConfig& box = scenario_.run.sim.world.boxes[i];
    const std::optional<Pose2> at = world.box_placement(static_cast<int>(i));
    if (at && box.window.active(middle)) boxes.push_back({static_cast<int>(i), *at, box.size});
  }
  const render::VMapPicture picture =
      draw(memory.layer_of(day.weekday, hour), day.day, day.weekday, boxes, {},
           last_pose_[hour] ? *last_pose_[hour] : runner_.simulation().true_pose(), hour);
  char name[64];
  std::snprintf(name, sizeof name, "day%lld_%s_h%02d.png", static_cast<long long>(day.day + 1),
                std::string(weekday_name(day.weekday)).c_str(), hour);
  io::write_file_atomically(folder_ / "vmaps" / name, render::encode_png(picture.image));
}

void RunPictures::finish(const std::vector<mission::DayStats>& days,
                         const std::vector<render::DayRow>& baseline) {
  if (!scenario_.pictures.learning_curve || days.empty()) return;
  const Stopwatch watch(seconds_);
  std::vector<render::DayRow> rows;
  for (const mission::DayStats& d : days) rows.push_back(to_row(d));
  render::LearningCurveStyle style;
  style.title =
      scenario_.name + ": learning curve" + (scenario_.run.conditioning_enabled ? "" : " (conditioning off)");
  io::write_file_atomically(folder_ / "days.png",
                            render::encode_png(render::render_learning_curve(rows, baseline, style)));
}

std::vector<render::DayRow> read_days_csv(const std::filesystem::path& file) {
  const std::string text = io::read_file(file);
  io::LineReader lines(text);
  if (!lines.next()) throw InputError(file.string() + ": empty, expected the header of a days.csv file");
  const std::string_view header = lines.words().empty() ? "" : lines.words()[0];
  if (!header.starts_with("day,weekday,errands,errands_ok,bumps,dangers")) {
    throw InputError::at(file.string(), lines.number(),
                         "not a days.csv file (its header must start with "
                         "day,weekday,errands,errands_ok,bumps,dangers)");
  }
  std::vector<render::DayRow> rows;
  while (lines.next()) {
    std::vector<std::string_view> cells;
    const std::string_view line = lines.words()[0];
    for (std::size_t start = 0; start <= line.size();) {
      const std::size_t comma = std::min(line.find(',', start), line.size());
      cells.push_back(line.substr(start, comma - start));
      start = comma + 1;
    }
    const auto number = [&](std::size_t i) {
      const std::optional<int> v = i < cells.size() ? io::parse_number<int>(cells[i]) : std::nullopt;
      if (!v || *v < 0)
        throw InputError::at(file.string(), lines.number(), "a row of days.csv needs whole numbers");
      return *v;
    };
    const std::optional<Weekday> weekday = cells.size() > 1 ? parse_weekday(cells[1]) : std::nullopt;
    if (!weekday) throw InputError::at(file.string(), lines.number(), "the weekday must be Mon..Fri");
    rows.push_back({number(0) - 1, *weekday, number(4), number(5), number(3), number(2)});
  }
  return rows;
}

}  // namespace groundhog::app
