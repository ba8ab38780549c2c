#include <set>
#include <string>

#include <groundhog/core/calendar_window.h>

namespace groundhog {

ConfigProblem find_problem(const CalendarWindow& w) {
  ConfigCheck check;
  check.in(w.from, "from", 0.0, kSecondsPerDay)
      .in(w.to, "to", 0.0, kSecondsPerDay)
      .that(w.from < w.to, &w.to, "to", "the window must end after it starts (from < to)");
  std::set<int> seen;
  for (std::size_t i = 0; i < w.weeks.size(); ++i) {
    const std::string key = "weeks[" + std::to_string(i) + "]";
    check.in(w.weeks[i], key, 1, kMaxCalendarWeek)
        .that(seen.insert(w.weeks[i]).second, &w.weeks[i], key,
              "week " + std::to_string(w.weeks[i]) + " is given twice");
  }
  check.in(w.first_day, "first_day", std::int64_t{1}, kMaxCalendarDay)
      .in(w.last_day, "last_day", std::int64_t{1}, kMaxCalendarDay)
      .that(w.first_day <= w.last_day, &w.last_day, "last_day",
            "the window must end on or after its first day (first_day <= last_day)");
  return std::move(check).problem();
}

}  // namespace groundhog
