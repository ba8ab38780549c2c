#include "dock_watch.h"

#include <algorithm>
#include <limits>

#include <groundhog/core/geometry.h>

namespace groundhog::mission {
namespace {

// Objects this close to the dock [m] (beyond their own size and the robot's radius) could touch the waiting
// robot, so the runner steps physics instead of skipping while they are about.
constexpr double kDockClearance = 0.5;
// [m] Kept beyond where a crowd's people can be (within lateral_spread of the route, plus their radius): a
// safety margin, since a wrong skip would change what the robot meets.
constexpr double kCrowdMargin = 0.3;

double distance_to_polyline(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& line) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < line.size(); ++i) {
    const Eigen::Vector2d ab = line[i] - line[i - 1];
    const double len2 = ab.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((p - line[i - 1]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (line[i - 1] + u * ab - p).norm());
  }
  return best;
}

}  // namespace

DockWatch::DockWatch(const Pose2& dock, const sim::SimulationConfig& config) {
  const double reach = config.robot.radius + kDockClearance;
  for (const sim::CrowdFlowConfig& flow : config.world.crowd_flows) {
    if (distance_to_polyline(dock.p_W, flow.route) <=
        flow.lateral_spread + flow.radius + reach + kCrowdMargin)
      near_.push_back(flow.window);
  }
  for (const sim::CrowdReplayConfig& replay : config.world.crowd_replays) {
    const Eigen::Vector2d margin = Eigen::Vector2d::Constant(replay.radius + reach);
    if ((dock.p_W.array() >= (replay.region_min - margin).array()).all() &&
        (dock.p_W.array() <= (replay.region_max + margin).array()).all()) {
      near_.push_back(replay.window);
    }
  }
  // A hazard that comes and goes under a wheel drops it: step while it is there. One that is always there
  // does the same to a waiting robot at every moment, so nothing a skip passes over changes.
  const double wheel_reach = 0.5 * config.robot.drive.wheel_separation + kDockClearance;
  for (const sim::HazardConfig& hazard : config.world.hazards) {
    if (!hazard.window.always() && distance_to_polygon(dock.p_W, hazard.polygon) <= wheel_reach)
      near_.push_back(hazard.window);
  }
  for (const sim::BoxConfig& box : config.world.boxes) {
    for (const auto& placement : box.placements) {
      if (placement && (placement->p_W - dock.p_W).norm() <= 0.5 * box.size.norm() + reach) {
        near_.push_back(box.window);
        break;
      }
    }
  }
}

double DockWatch::first_busy(const WorkCalendar& calendar, double from, double to) const {
  double first = to;
  for (const CalendarWindow& window : near_) {
    for (std::int64_t day = calendar.at(from).day; WorkCalendar::start_of_day(day) < to; ++day) {
      const WeekTime start_of = calendar.at(WorkCalendar::start_of_day(day));
      if (!window.on_day(day, start_of.weekday)) continue;
      const double open = WorkCalendar::start_of_day(day) + window.from;
      const double close = WorkCalendar::start_of_day(day) + window.to;
      if (close > from) first = std::min(first, std::max(open, from));
    }
  }
  return first;
}

}  // namespace groundhog::mission
