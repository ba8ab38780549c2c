#include "run_outputs.h"

#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sys/resource.h>

#include <nlohmann/json.hpp>

#include <groundhog/conditioning/rescorla_wagner.h>
#include <groundhog/core/version.h>
#include <groundhog/io/days_file.h>
#include <groundhog/io/model_file.h>
#include <groundhog/io/text_format.h>

#include "build_commit.h"
#include "map_report.h"
#include "run_files.h"

namespace groundhog::app {
namespace {

// The process's peak resident memory so far [MiB]: what a cluster task must be given.
double peak_memory_mib() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux counts KiB
}

// Decimals of V and positions in the CSV files.
constexpr int kVDecimals = 6;
constexpr int kPositionDecimals = 4;

std::string fixed(double value, int decimals) { return io::format_fixed(value, decimals); }

void append_day(std::string& row, const WeekTime& time) {
  row += std::to_string(time.day + 1);
  row += ',';
  row += weekday_name(time.weekday);
  row += ',';
  row += clock_text(time.second_of_day);
  row += ',';
}

// Exact: a reader re-derives eq. 4.2 and the cell from these columns to the last bit.
void append_exact_pose(std::string& row, const Pose2& pose) {
  row += io::format_number(pose.x()) + ',' + io::format_number(pose.y()) + ',' +
         io::format_number(rad_to_deg(pose.theta));
}

void append_pose(std::string& row, const Pose2& pose) {
  row += fixed(pose.x(), kPositionDecimals) + ',' + fixed(pose.y(), kPositionDecimals) + ',' +
         fixed(rad_to_deg(pose.theta), 2);
}

}  // namespace

io::DayRecord day_record(const mission::DayStats& d) {
  io::DayRecord r;
  r.day = d.day;
  r.weekday = d.weekday;
  r.errands = d.errands;
  r.errands_ok = d.errands_ok;
  r.bumps = d.bumps;
  r.dangers = d.dangers;
  r.approaches = d.approaches;
  r.distance = d.distance;
  r.approached = d.approached;
  r.timeouts = d.timeouts;
  if (d.errands_ok > 0) r.mean_errand_time = d.errand_time / d.errands_ok;
  if (d.errand_shortest > 0.0) r.path_over_shortest = d.errand_distance / d.errand_shortest;
  r.replans = d.replans;
  r.updates = d.updates;
  r.off_grid_events = d.off_grid_events;
  return r;
}

std::string clock_text(double second_of_day, int decimals) {
  assert(decimals >= 0 && decimals <= 6);
  const double scale = std::pow(10.0, decimals);
  // Truncated, not rounded, so that 10:59:59.9996 stays in the hour it belongs to.
  const auto ticks = static_cast<std::int64_t>(std::floor(second_of_day * scale));
  const auto scale_int = static_cast<std::int64_t>(scale);
  const std::int64_t s = ticks / scale_int;
  char text[32];
  std::snprintf(text, sizeof text, "%02d:%02d:%02d", static_cast<int>(s / 3600),
                static_cast<int>(s / 60 % 60), static_cast<int>(s % 60));
  std::string out = text;
  if (decimals > 0) {
    std::string fraction = std::to_string(ticks % scale_int);
    out += '.' + std::string(static_cast<std::size_t>(decimals) - fraction.size(), '0') + fraction;
  }
  return out;
}

RunOutputs::RunOutputs(const std::filesystem::path& folder, const scenario::Scenario& scenario)
    : folder_(folder),
      scenario_(scenario),
      updates_(folder / run_files::kUpdates),
      events_(folder / run_files::kEvents),
      errands_(folder / run_files::kErrands),
      days_(folder / run_files::kDays) {
  updates_.write(
      "day,weekday,clock,hour,kind,event,cell_x,cell_y,v_before,v_after,robot_x,robot_y,robot_theta_deg,"
      "event_x,event_y,layer_weekday,sensed_clock\n");
  events_.write(
      "day,weekday,clock,second,event,robot_x,robot_y,robot_theta_deg,tick_clock,event_x,event_y,cell_x,"
      "cell_y\n");
  errands_.write("day,weekday,start,end,place,status,duration_s,distance_m,shortest_m,bumps,replans\n");
  days_.write(io::kDaysHeader);
  if (scenario.outputs.trajectory) {
    trajectory_.emplace(folder / run_files::kTrajectory);
    trajectory_->write("day,weekday,clock,x,y,heading_deg\n");
  }
}

// The first pose at or after each whole second of simulated time the robot drives or stands through.
void RunOutputs::on_motion(const mission::MotionSample& s) {
  if (!trajectory_ || s.t + 1e-9 < next_trajectory_s_) return;
  const double second = std::floor(s.t + 1e-9);
  row_.clear();
  append_day(row_, scenario_.run.calendar().at(second));
  append_pose(row_, Pose2(s.robot.x(), s.robot.y(), s.robot_heading));
  row_ += '\n';
  trajectory_->write(row_);
  next_trajectory_s_ = second + 1.0;
}

void RunOutputs::on_update(const conditioning::Update& u) {
  row_.clear();
  append_day(row_, u.time);
  if (u.hour) row_ += std::to_string(*u.hour);
  row_ += ',';
  row_ += conditioning::update_kind_name(u.kind);
  row_ += ',';
  if (u.event) row_ += conditioning::event_name(*u.event);
  row_ += ',' + std::to_string(u.cell.x) + ',' + std::to_string(u.cell.y) + ',' +
          fixed(u.v_before, kVDecimals) + ',' + fixed(u.v_after, kVDecimals) + ',';
  append_exact_pose(row_, u.robot);
  row_ += ',';
  if (u.event_position) {
    row_ += io::format_number(u.event_position->x()) + ',' + io::format_number(u.event_position->y());
  } else {
    row_ += ',';
  }
  row_ += ',';
  if (u.weekday) row_ += weekday_name(*u.weekday);
  row_ += ',';
  if (u.sensed) row_ += clock_text(u.sensed->second_of_day, 3);
  row_ += '\n';
  updates_.write(row_);
  ++unfinished_.updates;
}

void RunOutputs::on_event(const mission::PlacedEvent& e) {
  row_.clear();
  append_day(row_, e.event.time);
  row_ +=
      fixed(e.event.time.second_of_day, 3) + ',' + std::string(conditioning::event_name(e.event.type)) + ',';
  append_pose(row_, e.event.robot);
  row_ += ',' + clock_text(e.tick.second_of_day) + ',' + fixed(e.placed.position.x(), kPositionDecimals) +
          ',' + fixed(e.placed.position.y(), kPositionDecimals) + ',';
  if (e.placed.cell)
    row_ += std::to_string(e.placed.cell->x) + ',' + std::to_string(e.placed.cell->y);
  else
    row_ += ',';
  row_ += '\n';
  events_.write(row_);
  unfinished_.count(e.event.type);
}

WeekTime errand_start(const WorkCalendar& calendar, const mission::ErrandRecord& record) {
  const double midnight = WorkCalendar::start_of_day(record.day);
  WeekTime start = calendar.at(midnight);
  start.second_of_day = std::min(record.start - midnight, kSecondsPerDay);
  return start;
}

std::string errand_end_text(const mission::ErrandRecord& record) {
  return clock_text(std::min(record.end - WorkCalendar::start_of_day(record.day), kSecondsPerDay));
}

void RunOutputs::on_errand(const mission::ErrandRecord& r) {
  row_.clear();
  append_day(row_, errand_start(scenario_.run.calendar(), r));
  row_ += errand_end_text(r) + ',' + r.place + ',' + mission::errand_status_name(r.status) + ',' +
          fixed(r.end - r.start, 1) + ',' + fixed(r.distance, 3) + ',' + fixed(r.shortest, 3) + ',' +
          std::to_string(r.bumps) + ',' + std::to_string(r.replans) + '\n';
  errands_.write(row_);
  ++unfinished_.errands;
  if (r.status == mission::ErrandStatus::kDone)
    ++unfinished_.errands_ok;
  else
    ++unfinished_.timeouts;
}

void RunOutputs::on_day_end(const mission::DayStats& d) {
  days_.write(io::format_day(day_record(d)));
  unfinished_ = mission::DayStats{};
}

void RunOutputs::on_progress(double /*t*/, const mission::DayStats& today) {
  unfinished_.distance = today.distance;
  unfinished_.replans = today.replans;
  unfinished_.off_grid_events = today.off_grid_events;
}

mission::DayStats RunOutputs::totals(const mission::WeekdayRunner& runner, bool interrupted) const {
  mission::DayStats t = runner.totals();
  if (interrupted) t += unfinished_;
  return t;
}

nlohmann::ordered_json RunOutputs::summary(const mission::WeekdayRunner& runner, bool interrupted,
                                           double wall_time, double picture_time) const {
  const scenario::Scenario& s = scenario_;
  const mission::DayStats t = totals(runner, interrupted);
  nlohmann::ordered_json j;
  j["scenario"] = s.name;
  j["scenario_file"] = s.file.string();
  j["outputs_version"] = kOutputsVersion;
  j["version"] = kVersion;
  j["commit"] = GROUNDHOG_COMMIT;
  j["seed"] = s.run.seed;
  // Only for a run that continues a memory, so that other summaries stay as they were.
  if (!memory_in_.empty()) j["memory_in"] = memory_in_;
  j["days"] = runner.days().size();
  j["days_requested"] = s.run.days;
  j["start"] = {{"weekday", std::string(weekday_name(s.run.start_weekday))},
                {"time", clock_text(s.run.start_time)},
                {"day", s.run.first_day + 1}};
  j["interrupted"] = interrupted;
  j["conditioning_enabled"] = s.run.learns();
  // The thesis's rule, the default, is not named, so that its summaries stay those of before the models.
  if (s.run.learning.model != conditioning::ModelKind::kRescorlaWagner)
    j["learning_model"] = std::string(conditioning::model_name(s.run.learning.model));
  j["grid"] = {{"origin_x", s.run.grid.origin().x()},
               {"origin_y", s.run.grid.origin().y()},
               {"cell_size_m", s.run.grid.cell_size()},
               {"cols", s.run.grid.cols()},
               {"rows", s.run.grid.rows()}};
  if (s.run.sim.world.map) j["map"] = map_json(s.run.sim.world);
  j["keying"] =
      s.run.conditioning.keying == conditioning::LayerKeying::kHourOfDay ? "hour_of_day" : "weekday_hour";
  j["event_pose"] = s.run.conditioning.event_pose == conditioning::EventPose::kTick ? "tick" : "sensed";
  j["event_distance_m"] = s.run.conditioning.event_distance;
  nlohmann::ordered_json beta;
  for (conditioning::EventType type : conditioning::kAllEventTypes) {
    beta[std::string(conditioning::event_name(type))] = s.run.conditioning.beta_of(type);
  }
  j["beta"] = beta;
  j["alpha"] = s.run.conditioning.alpha;
  j["totals"] = {{"errands", t.errands},
                 {"errands_ok", t.errands_ok},
                 {"timeouts", t.timeouts},
                 {"bumps", t.bumps},
                 {"dangers", t.dangers},
                 {"approaches", t.approaches},
                 {"approached", t.approached},
                 {"distance_m", t.distance},
                 {"replans", t.replans},
                 {"updates", t.updates},
                 {"off_grid_events", t.off_grid_events},
                 {"memory_cells", runner.model().stored_count()}};
  j["wall_time_s"] = wall_time;
  j["picture_time_s"] = picture_time;
  j["sim_time_s"] = runner.time() - s.run.start();
  j["peak_memory_mib"] = peak_memory_mib();
  return j;
}

void RunOutputs::commit(const mission::WeekdayRunner& runner, const nlohmann::ordered_json& j) {
  const scenario::Scenario& s = scenario_;
  io::write_file_atomically(folder_ / run_files::kResolvedScenario, s.resolved);
  // A path or name that is not UTF-8 is written with U+FFFD for its bad bytes: JSON must be UTF-8.
  io::write_file_atomically(folder_ / run_files::kSummary,
                            j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n");
  io::save_model(runner.model(), folder_ / run_files::kMemory);
  updates_.commit();
  events_.commit();
  errands_.commit();
  days_.commit();
  if (trajectory_) trajectory_->commit();
}

}  // namespace groundhog::app
