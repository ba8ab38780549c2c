#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include <groundhog/conditioning/conditioning_config.h>
#include <groundhog/conditioning/event.h>
#include <groundhog/conditioning/learning_config.h>
#include <groundhog/conditioning/learning_model.h>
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

/// The conditioning unit (4.5, Fig 4.6): once a second it places the buffered events in their cells
/// (eq. 4.2) and hands them to the model (Algorithm 1), and tells it of a pass with nothing happening in
/// the robot's cell (Algorithm 2): on entering it, or sitting in it when the hour changes, or, with
/// PassTiming::kLeave, on leaving it with no event placed there during the visit.
class ConditioningUnit {
 public:
  /// The placement configuration must be sound (find_problem returns ""), and so must `explore`.
  ConditioningUnit(const ConditioningConfig& config, PassTiming pass, std::unique_ptr<LearningModel> model,
                   const ExploreConfig& explore = {});
  /// The thesis's unit: Rescorla-Wagner on `memory`, passes counted on entering.
  ConditioningUnit(const ConditioningConfig& config, Memory memory);

  /// Runs Algorithms 1 then 2 at `input.now`. A cell raised in this tick is not lowered in it: the US was
  /// met there this second.
  TickReport tick(const TickInput& input);

  /// Not owned; nullptr to stop reporting. Called synchronously inside tick().
  void set_listener(UpdateListener* listener) { model_->set_listener(listener); }

  const LearningModel& model() const { return *model_; }
  /// The model's cost map at `now`, with ExploreConfig's rule applied: a cell not tried (passed or hurt
  /// in) at this hour of the day for explore.after_s — or, never tried at this hour, at any hour — costs
  /// explore.scale of its V, so that the planner goes there again and the model can learn that it changed.
  /// The oracle's map is its own: it learns nothing.
  CostMap cost_map(const WeekTime& now) const;
  const ConditioningConfig& config() const { return config_; }
  /// Totals since construction.
  std::int64_t off_grid_events() const { return off_grid_events_; }

  /// Forget where the robot was, so that the next tick counts its cell as entered (used after a jump). A
  /// visit cut short so is not judged.
  void reset_robot_track() {
    previous_cell_.reset();
    visit_.reset();
  }

 private:
  // The visit of one cell within one hour, judged when it ends (PassTiming::kLeave).
  struct Visit {
    CellIndex cell;
    bool hurt = false;  // an event was placed in the cell during the visit
    WeekTime last;      // its last tick
    Pose2 robot;        // the robot's pose then
  };

  void judge_visit(const TickInput& input, std::optional<CellIndex> cell, bool moved_on);
  bool raised_now(CellIndex cell) const;
  // A trial in a cell at a moment, for the exploration rule.
  void tried(CellIndex cell, const WeekTime& time);

  ConditioningConfig config_;
  PassTiming pass_;
  std::unique_ptr<LearningModel> model_;
  ExploreConfig explore_;
  std::unordered_map<std::int64_t, double> tried_at_hour_;  // by linear cell * 24 + hour: [s] absolute
  std::unordered_map<std::int64_t, double> tried_;          // by linear cell: [s] absolute
  std::optional<double> first_tick_;                        // [s] absolute
  std::optional<CellIndex> previous_cell_;
  std::int64_t previous_hour_ = -1;
  std::optional<Visit> visit_;
  std::int64_t off_grid_events_ = 0;
  std::vector<CellIndex> raised_this_tick_;  // reused between ticks
};

}  // namespace groundhog::conditioning
