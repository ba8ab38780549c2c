#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>

#include <Eigen/Geometry>

#include <groundhog/conditioning/conditioning_config.h>
#include <groundhog/conditioning/learning_model.h>
#include <groundhog/mission/mission_config.h>
#include <groundhog/mission/run_config.h>
#include <groundhog/mission/run_observer.h>
#include <groundhog/planning/grid_planner.h>
#include <groundhog/planning/path_follower.h>
#include <groundhog/sim/simulation.h>

namespace groundhog::mission {

/// How a run ended.
enum class RunStatus { kDone, kInterrupted };

/// Runs the robot's weekdays (the loop of the thesis's Fig 4.6): it waits at its dock, runs its errands or
/// its scripted route, and every simulated second the conditioning unit learns from the events of that
/// second; the path planner plans over the current hour's V-map and plans again when V changes on the
/// remaining path, after a reflex, and when the hour changes. Each day after the first starts afresh from
/// the configuration (the simulation built anew: the robot on its start pose, the boxes at their first
/// placements); only the memory carries over.
class WeekdayRunner {
 public:
  /// `model` continues what a saved model learned; its kind, grid (and keying) must be the configuration's.
  explicit WeekdayRunner(const RunConfig& config,
                         std::unique_ptr<conditioning::LearningModel> model = nullptr);
  ~WeekdayRunner();
  WeekdayRunner(const WeekdayRunner&) = delete;
  WeekdayRunner& operator=(const WeekdayRunner&) = delete;

  /// Not owned; may be nullptr.
  void set_observer(RunObserver* observer);

  /// Runs every day. When `stop` becomes true, the run finishes the current second and returns kInterrupted.
  RunStatus run(const std::atomic<bool>* stop = nullptr);

  /// What has been learned.
  const conditioning::LearningModel& model() const;
  /// Simulated time [s] since midnight of day 0.
  double time() const;
  /// Totals over the days run so far.
  const DayStats& totals() const;
  /// The days completed, in order.
  const std::vector<DayStats>& days() const;
  /// Today's simulation: the reference is valid until the next day starts, so fetch it anew each time.
  const sim::Simulation& simulation() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace groundhog::mission
