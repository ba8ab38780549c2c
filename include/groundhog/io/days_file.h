#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <groundhog/core/week_time.h>

namespace groundhog::io {

/// One row of days.csv (docs/outputs.md): what one simulated weekday came to.
struct DayRecord {
  std::int64_t day = 0;  ///< 0-based index of the simulated weekday; the file counts from 1
  Weekday weekday = Weekday::kMonday;
  int errands = 0;        ///< errands set
  int errands_ok = 0;     ///< errands done
  int bumps = 0;          ///< bumper events
  int dangers = 0;        ///< "I am in danger" events
  int approaches = 0;     ///< "I approach something" events
  double distance = 0.0;  ///< driven [m]; the file keeps mm
  int approached = 0;     ///< "something approaches me" events
  int timeouts = 0;       ///< errands not done
  /// Mean duration of the errands done [s], to 0.1 s in the file; none when none was done.
  std::optional<double> mean_errand_time;
  /// Driven over shortest length of the errands done [1], to 1e-4 in the file; none without a shortest.
  std::optional<double> path_over_shortest;
  int replans = 0;                   ///< times a path was planned again
  std::int64_t updates = 0;          ///< changes of V
  std::int64_t off_grid_events = 0;  ///< events placed outside the conditioning grid
};

/// The largest day number of a days.csv row: the last of the longest run a scenario allows (run.start.day
/// and run.days each at most mission::kMaxDays). A larger one is refused, not drawn over a billion days.
inline constexpr std::int64_t kMaxDayNumber = 200'000;

/// The first line of days.csv, its column names, with the newline.
inline constexpr std::string_view kDaysHeader =
    "day,weekday,errands,errands_ok,bumps,dangers,approaches,distance_m,approached,timeouts,mean_errand_s,"
    "path_over_shortest,replans,updates,off_grid_events\n";

/// One row of days.csv, with the newline.
std::string format_day(const DayRecord& day);

/// Reads the rows of a days.csv text: the header, then one row of every column a day. A problem throws
/// InputError "source:line: what is wrong".
std::vector<DayRecord> parse_days(std::string_view text, const std::string& source);
/// parse_days of a file; a missing or unreadable file is an InputError too.
std::vector<DayRecord> load_days(const std::filesystem::path& path);

}  // namespace groundhog::io
