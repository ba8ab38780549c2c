#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <groundhog/conditioning/conditioning_config.h>
#include <groundhog/conditioning/event.h>
#include <groundhog/conditioning/memory.h>
#include <groundhog/conditioning/update.h>
#include <groundhog/core/pose2.h>
#include <groundhog/core/week_time.h>

namespace groundhog::conditioning {

/// What one tick reads: the clock, the robot's pose and the events buffered during the last second.
struct TickInput {
  WeekTime now;
  Pose2 robot;
  std::span<const Event> events;
};

/// What one tick did.
struct TickReport {
  int increases = 0;
  int decreases = 0;
  int erased_cells = 0;
  int off_grid_events = 0;  ///< events whose position fell off the grid: counted, not stored
  bool robot_off_grid = false;
};

/// The conditioning unit (4.5, Fig 4.6): once a second it raises V where the buffered events happened
/// (Algorithm 1) and lowers it in the cell the robot has just entered, or sits in when the hour changes
/// (Algorithm 2).
class ConditioningUnit {
 public:
  /// The configuration must be sound (find_problem returns ""); the memory's keying is the config's.
  ConditioningUnit(const ConditioningConfig& config, Memory memory);

  /// Runs Algorithms 1 then 2 at `input.now`. A cell raised in this tick is not lowered in it: the US was
  /// met there this second.
  TickReport tick(const TickInput& input);

  /// Not owned; nullptr to stop reporting. Called synchronously inside tick().
  void set_listener(UpdateListener* listener) { listener_ = listener; }

  const Memory& memory() const { return memory_; }
  const ConditioningConfig& config() const { return config_; }
  /// Totals since construction.
  std::int64_t off_grid_events() const { return off_grid_events_; }

  /// Forget where the robot was, so that the next tick counts its cell as entered (used after a jump).
  void reset_robot_track() { previous_cell_.reset(); }

 private:
  void increase(const TickInput& input, const Event& event, int layer, TickReport& report);
  void decrease(const TickInput& input, CellIndex cell, int layer, TickReport& report);
  void notify(const Update& update) const;

  ConditioningConfig config_;
  Memory memory_;
  UpdateListener* listener_ = nullptr;
  std::optional<CellIndex> previous_cell_;
  std::int64_t previous_hour_ = -1;
  std::int64_t off_grid_events_ = 0;
  std::vector<CellIndex> raised_this_tick_;  // reused between ticks
};

}  // namespace groundhog::conditioning
