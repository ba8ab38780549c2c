#include "run_pictures.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include <groundhog/io/atomic_file.h>
#include <groundhog/render/png.h>
#include <groundhog/render/v_map.h>

#include "run_files.h"
#include "run_outputs.h"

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

// The start of an hour of a day: the moment whose cost map a day's picture of that hour shows.
WeekTime hour_of(const mission::DayStats& day, int hour) {
  return {day.day, day.weekday, hour * kSecondsPerHour};
}

render::DayRow to_row(const io::DayRecord& d) {
  return {d.day, d.weekday, d.bumps, d.dangers, d.errands_ok, d.errands, d.timeouts};
}

}  // namespace

RunPictures::RunPictures(const std::filesystem::path& folder, const scenario::Scenario& scenario,
                         const mission::WeekdayRunner& runner)
    : folder_(folder), scenario_(scenario), runner_(runner), calendar_(scenario.run.calendar()) {
  if (scenario.pictures.vmaps_end_of_day) std::filesystem::create_directories(folder / run_files::kVMaps);
}

void RunPictures::on_event(const mission::PlacedEvent& e) { hours_.on_event(e); }

void RunPictures::on_progress(double t, const mission::DayStats& today) {
  hours_.on_progress(t, today, runner_.simulation());
  if (scenario_.pictures.time_lapse_day == calendar_.at(t).day + 1) film(t);
}

render::VMapPicture RunPictures::draw(const WeekTime& when, std::span<const sim::BoxState> boxes,
                                      std::span<const sim::PersonState> people, const Pose2& robot) const {
  const int hour = when.hour();
  // Marked where the conditioning put them, in the hour of the tick that did.
  std::vector<render::EventMarker> markers;
  for (const mission::PlacedEvent& e : hours_.events(hour))
    markers.push_back({e.event.type, e.placed.position});
  render::VMapScene scene(runner_.model().cost_map(when));
  scene.world = &scenario_.run.sim.world;
  scene.boxes = boxes;
  scene.people = people;
  scene.robot = robot;
  scene.trail = hours_.trail(hour);
  scene.events = markers;
  scene.conditioning = scenario_.run.conditioning;
  scene.scenario_name = scenario_.name;
  scene.day = when.day;
  scene.weekday = when.weekday;
  render::VMapStyle style;
  style.pixels_per_metre = scenario_.pictures.pixels_per_metre;
  style.view = scenario_.pictures.view;
  return render::render_v_map(scene, style);
}

void RunPictures::film(double t) {
  if (video_failed_ || t < next_frame_) return;
  const Stopwatch watch(seconds_);
  const sim::Simulation& sim = runner_.simulation();
  const std::vector<sim::BoxState> boxes = sim.world().boxes();
  const WeekTime now = calendar_.at(t);
  const render::VMapPicture picture = draw(now, boxes, sim.world().people(), sim.true_pose());
  if (!video_.is_open()) {
    const std::filesystem::path path =
        folder_ / (std::string(run_files::kTimeLapsePrefix) + std::to_string(now.day + 1) +
                   std::string(run_files::kTimeLapseSuffix));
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
    for (int hour = 0; hour < kHoursPerDay; ++hour) {
      const bool named = std::find(scenario_.pictures.hours.begin(), scenario_.pictures.hours.end(), hour) !=
                         scenario_.pictures.hours.end();
      // Unnamed, the hours in which the robot moved or was hurt and whose map holds any V.
      const bool active = hours_.trail(hour).size() > 1 || !hours_.events(hour).empty();
      const bool wanted = scenario_.pictures.hours.empty()
                              ? active && !runner_.model().cost_map(hour_of(day, hour)).empty()
                              : named;
      if (wanted) draw_hour(day, hour);
    }
  }
  hours_.on_day_end();
}

void RunPictures::draw_hour(const mission::DayStats& day, int hour) {
  const std::vector<sim::BoxState> boxes = hours_.boxes(hour);
  // A robot not seen in that hour is drawn where it is now.
  const render::VMapPicture picture = draw(hour_of(day, hour), boxes, hours_.people(hour),
                                           hours_.last_pose(hour).value_or(runner_.simulation().true_pose()));
  char name[64];
  std::snprintf(name, sizeof name, "day%lld_%s_h%02d.png", static_cast<long long>(day.day + 1),
                std::string(weekday_name(day.weekday)).c_str(), hour);
  io::write_file_atomically(folder_ / run_files::kVMaps / name, render::encode_png(picture.image));
  drawn_.push_back({day.day, day.weekday, hour, std::string(run_files::kVMaps) + "/" + name,
                    picture.image.width, picture.image.height, picture.transform, picture.plot});
}

void RunPictures::finish(const std::vector<mission::DayStats>& days,
                         const std::vector<io::DayRecord>& baseline) {
  if (!scenario_.pictures.learning_curve || days.empty()) return;
  const Stopwatch watch(seconds_);
  std::vector<render::DayRow> rows;
  for (const mission::DayStats& d : days) rows.push_back(to_row(day_record(d)));
  std::vector<render::DayRow> baseline_rows;
  for (const io::DayRecord& d : baseline) baseline_rows.push_back(to_row(d));
  render::LearningCurveStyle style;
  style.title = scenario_.name + ": learning curve" + (scenario_.run.learns() ? "" : " (conditioning off)");
  io::write_file_atomically(
      folder_ / run_files::kLearningCurve,
      render::encode_png(render::render_learning_curve(rows, baseline_rows, style).image));
}

}  // namespace groundhog::app
