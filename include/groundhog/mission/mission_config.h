#pragma once

#include <string>
#include <vector>

#include <groundhog/core/pose2.h>

namespace groundhog::mission {

/// One errand: at a time of day, go from the dock to a place and come back.
struct Errand {
  std::string place;
  Pose2 goal;
  double start = 0.0;  ///< [s] since midnight
};

/// One leg of a scripted route: drive to a place, then fire a trigger ("back_at_start") if it names one.
struct RouteStep {
  std::string place;
  Pose2 goal;
  std::string trigger;
};

/// Who drives a scripted route.
enum class RouteDriver {
  kPlanner,  ///< the path planner, as errands are driven
  /// The thesis's driver at the keyboard (5.2): "the shortest path ... close to the corners", and where the
  /// cells on the way "already have a V-value", "the cells where the V-value is the smallest". Grid paths
  /// that avoid every remembered cell of the hour if any way does, else go through the lowest V, pulled
  /// taut round the corners.
  kThesis,
};

/// What the robot does each weekday: errands at given times, or a scripted route driven once a day (the
/// thesis's hand-driven experiments).
struct MissionConfig {
  std::string dock_place = "dock";
  Pose2 dock;                    ///< where the robot waits between errands
  std::vector<Errand> errands;   ///< sorted by start time, the same every weekday
  std::vector<RouteStep> route;  ///< driven in order from route_start
  RouteDriver route_driver = RouteDriver::kPlanner;
  double route_start = 0.0;       ///< [s] since midnight
  double errand_timeout = 600.0;  ///< an errand (or a route leg) gives up after this long [s]
  /// A trip that times out is `stuck` when the robot stayed within stuck_distance [m] of where it ended over
  /// its last stuck_window [s] ...
  double stuck_window = 60.0;
  double stuck_distance = 0.5;
  /// ... and `hurt_repeatedly`, first, when this many events of one kind fell in one cell.
  int hurt_repeatedly = 5;
  /// Give a trip up as soon as it is hurt repeatedly, rather than repeat the same hurt until the time-out:
  /// the robot then heads home (a reflex and a replan that lead back into one place would go on for ever).
  /// Off, the thesis's robot, which has no such rule.
  bool give_up_when_hurt = false;
  /// When V changes on the path ahead: 0 plans again at once (each second while the robot learns there);
  /// above 0 re-costs the path ahead over the hour's V and plans again only when that cost has risen by more
  /// than this fraction since the path was planned [1], so that V falling on it, or rising a little, keeps
  /// the robot on its way (what a navigation stack's replanning threshold does).
  double replan_hysteresis = 0.0;
};

}  // namespace groundhog::mission
