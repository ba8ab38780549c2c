#pragma once

#include <vector>

#include <groundhog/core/calendar_window.h>
#include <groundhog/core/pose2.h>
#include <groundhog/core/week_time.h>
#include <groundhog/sim/simulation.h>

namespace groundhog::mission {

/// What could reach the robot waiting at its dock: the calendar windows of the crowds, replays and boxes near
/// it, and of the hazards that come and go within its wheels' reach. While none is open the runner may skip
/// physics (docs/missions.md, "Skipping ahead").
class DockWatch {
 public:
  DockWatch(const Pose2& dock, const sim::SimulationConfig& config);
  /// The first moment in [from, to) [s] when a window near the dock is open; `to` if none is.
  double first_busy(const WorkCalendar& calendar, double from, double to) const;

 private:
  std::vector<CalendarWindow> near_;
};

}  // namespace groundhog::mission
