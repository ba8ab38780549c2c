#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include <groundhog/io/atomic_file.h>
#include <groundhog/io/days_file.h>
#include <groundhog/mission/run_observer.h>
#include <groundhog/mission/weekday_runner.h>
#include <groundhog/scenario/scenario.h>

namespace groundhog::app {

/// The files a run writes in its output folder (docs/outputs.md): updates.csv, events.csv, errands.csv and
/// days.csv as the run goes, summary.json and memory.txt at the end. Each is written atomically: until
/// commit() nothing replaces what the folder held before.
class RunOutputs : public mission::RunObserver {
 public:
  RunOutputs(const std::filesystem::path& folder, const scenario::Scenario& scenario);

  void on_update(const conditioning::Update& update) override;
  void on_event(const mission::PlacedEvent& e) override;
  void on_errand(const mission::ErrandRecord& record) override;
  void on_day_end(const mission::DayStats& day) override;
  void on_progress(double t, const mission::DayStats& today) override;
  void on_motion(const mission::MotionSample& sample) override;

  /// The run's totals: the days completed, and after an interrupt also the day cut short, as far as the files
  /// have it (its errands, updates and events are the rows written; distance and replans as last reported).
  mission::DayStats totals(const mission::WeekdayRunner& runner, bool interrupted) const;

  /// The memory the run continues, as summary.json names it (`memory_in`); none by default.
  void continues(std::string memory) { memory_in_ = std::move(memory); }

  /// What summary.json holds. Times are wall seconds.
  nlohmann::ordered_json summary(const mission::WeekdayRunner& runner, bool interrupted, double wall_time,
                                 double picture_time) const;

  /// Writes summary.json and memory.txt, and commits every file.
  void commit(const mission::WeekdayRunner& runner, const nlohmann::ordered_json& summary);

 private:
  std::filesystem::path folder_;
  const scenario::Scenario& scenario_;
  io::AtomicFileWriter updates_;
  io::AtomicFileWriter events_;
  io::AtomicFileWriter errands_;
  io::AtomicFileWriter days_;
  std::optional<io::AtomicFileWriter> trajectory_;  // with outputs.trajectory
  double next_trajectory_s_ = 0.0;                  // [s] the next whole second to write
  mission::DayStats unfinished_;                    // the day under way, counted from what was written of it
  std::string row_;                                 // reused
  std::string memory_in_;
};

/// The version of what a run writes: raised on every change of an output's columns, statuses or formats that
/// a script reading the old ones would misread (CHANGELOG.md lists them).
inline constexpr int kOutputsVersion = 4;

/// A day as days.csv has it: its counts, and the means and ratios of its errands done.
io::DayRecord day_record(const mission::DayStats& day);

/// "HH:MM:SS" of a second of the day, with `decimals` digits of the second after a point ("HH:MM:SS.sss").
std::string clock_text(double second_of_day, int decimals = 0);
/// An errand's start, on the day it belongs to: its second of the day since that day's midnight, up to
/// 86400 for one midnight came before (errands.csv's day, weekday and start).
WeekTime errand_start(const WorkCalendar& calendar, const mission::ErrandRecord& record);
/// An errand's end as errands.csv writes it, since the midnight of its day: 24:00:00 when cut at midnight.
std::string errand_end_text(const mission::ErrandRecord& record);

}  // namespace groundhog::app
