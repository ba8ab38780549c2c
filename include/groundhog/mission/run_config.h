#pragma once

#include <cstdint>

#include <Eigen/Geometry>

#include <groundhog/conditioning/conditioning_config.h>
#include <groundhog/conditioning/grid.h>
#include <groundhog/core/week_time.h>
#include <groundhog/mission/mission_config.h>
#include <groundhog/planning/grid_planner.h>
#include <groundhog/planning/path_follower.h>
#include <groundhog/sim/simulation.h>

namespace groundhog::mission {

/// Everything a run needs, as plain values (the scenario module fills it from a file).
struct RunConfig {
  sim::SimulationConfig sim;
  MissionConfig missions;
  planning::PlannerConfig planner;
  planning::FollowerConfig follower;
  bool conditioning_enabled = true;
  conditioning::ConditioningConfig conditioning;
  conditioning::Grid grid{{0.0, 0.0}, 0.4, 1, 1};
  std::uint64_t seed = 1;
  WorkCalendar calendar;                      ///< the weekday of day 0
  double start_time = 8.0 * kSecondsPerHour;  ///< [s] since midnight of day 0
  int days = 1;
  /// Skip ahead while the robot waits at its dock and nothing can reach it (exact: see docs/missions.md).
  bool skip_idle = true;
};

/// What a run's planner covers [m]: the conditioning grid and the map.
Eigen::AlignedBox2d planning_bounds(const conditioning::Grid& grid, const sim::WorldConfig& world);
Eigen::AlignedBox2d planning_bounds(const RunConfig& config);

}  // namespace groundhog::mission
