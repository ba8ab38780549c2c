#pragma once

#include <cstdint>

#include <Eigen/Geometry>

#include <groundhog/conditioning/conditioning_config.h>
#include <groundhog/conditioning/grid.h>
#include <groundhog/conditioning/learning_config.h>
#include <groundhog/core/week_time.h>
#include <groundhog/mission/mission_config.h>
#include <groundhog/planning/grid_planner.h>
#include <groundhog/planning/path_follower.h>
#include <groundhog/sim/simulation.h>

namespace groundhog::mission {

/// The longest run [simulated weekdays]: far beyond any study, it keeps a typo from asking for absurd work.
inline constexpr int kMaxDays = 100'000;

/// Everything a run needs, as plain values: each module's config, and when the run starts and how long it
/// lasts (the scenario module fills it from a file; find_problem checks it).
struct RunConfig {
  sim::SimulationConfig sim;
  MissionConfig missions;
  planning::PlannerConfig planner;
  planning::FollowerConfig follower;
  /// Which model learns (learning.model: none is conditioning.enabled: false) and its options.
  conditioning::LearningConfig learning;
  /// The thesis's rule and where events are placed.
  conditioning::ConditioningConfig conditioning;
  conditioning::Grid grid{{0.0, 0.0}, 0.4, 1, 1};
  /// Skip ahead while the robot waits at its dock and nothing can reach it (exact: see docs/missions.md).
  bool skip_idle = true;

  Weekday start_weekday = Weekday::kMonday;   ///< the weekday of the run's first day
  double start_time = 8.0 * kSecondsPerHour;  ///< [s] since midnight of the run's first day
  /// The first day's index in the simulated calendar, 0-based: a run that continues another's memory can
  /// continue its calendar too, so that crowds and days are those of one longer run.
  std::int64_t first_day = 0;
  int days = 1;            ///< simulated weekdays
  std::uint64_t seed = 1;  ///< every random generator derives from it

  /// Whether anything is learned: a model other than none.
  bool learns() const { return learning.model != conditioning::ModelKind::kNone; }
  /// The calendar whose day first_day is start_weekday.
  WorkCalendar calendar() const;
  /// When the run starts [s since midnight of day 0].
  double start() const;
  /// Makes the run start at t [s since midnight of day 0] of the same calendar.
  void start_at(double t);
};

/// The first problem of the run's configuration, naming the field at fault; each module's find_problem
/// checks its own part, this one what spans them (the planner's grid over the world, the places).
ConfigProblem find_problem(const RunConfig& config);

/// What a run's planner covers [m]: the conditioning grid and the map.
Eigen::AlignedBox2d planning_bounds(const conditioning::Grid& grid, const sim::WorldConfig& world);
Eigen::AlignedBox2d planning_bounds(const RunConfig& config);

}  // namespace groundhog::mission
