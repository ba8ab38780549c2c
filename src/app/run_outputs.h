#pragma once

#include <filesystem>
#include <memory>
#include <string>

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

  /// Writes summary.json and memory.txt, and commits every file. Times are wall seconds.
  void commit(const mission::WeekdayRunner& runner, bool interrupted, double wall_time, double picture_time);

 private:
  std::filesystem::path folder_;
  const scenario::Scenario& scenario_;
  io::AtomicFileWriter updates_;
  io::AtomicFileWriter events_;
  io::AtomicFileWriter errands_;
  io::AtomicFileWriter days_;
  std::string row_;  // reused
};

/// The version of what a run writes: raised on every change of an output's columns, statuses or formats that
/// a script reading the old ones would misread (CHANGELOG.md lists them).
inline constexpr int kOutputsVersion = 3;

/// A day as days.csv has it: its counts, and the means and ratios of its errands done.
io::DayRecord day_record(const mission::DayStats& day);

/// "HH:MM:SS" of a second of the day, with `decimals` digits of the second after a point ("HH:MM:SS.sss").
std::string clock_text(double second_of_day, int decimals = 0);

}  // namespace groundhog::app
