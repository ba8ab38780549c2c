#include <algorithm>
#include <cassert>

#include <groundhog/conditioning/conditioning_unit.h>
#include <groundhog/conditioning/rescorla_wagner.h>
#include <groundhog/conditioning/rescorla_wagner_model.h>

namespace groundhog::conditioning {

namespace {}  // namespace

ConditioningUnit::ConditioningUnit(const ConditioningConfig& config, PassTiming pass,
                                   std::unique_ptr<LearningModel> model, const ExploreConfig& explore)
    : config_(config), pass_(pass), model_(std::move(model)), explore_(explore) {
  assert(!find_problem(config_));
  assert(model_ != nullptr);
  assert(explore_.after_s >= 0.0 && explore_.scale >= 0.0 && explore_.scale <= 1.0);
}

ConditioningUnit::ConditioningUnit(const ConditioningConfig& config, Memory memory)
    : ConditioningUnit(config, PassTiming::kEnter,
                       std::make_unique<RescorlaWagnerModel>(config, std::move(memory))) {}

TickReport ConditioningUnit::tick(const TickInput& input) {
  const std::int64_t increases = model_->reported(UpdateKind::kIncrease);
  const std::int64_t decreases = model_->reported(UpdateKind::kDecrease);
  const std::int64_t erases = model_->reported(UpdateKind::kErase);
  TickReport report;
  raised_this_tick_.clear();
  if (!first_tick_) first_tick_ = input.now.absolute_seconds();
  model_->on_time(input.now);

  // Algorithm 1: every event of the last second raises V where it happened, at the current hour.
  const Grid& grid = model_->grid();
  for (const Event& event : input.events) {
    const Placement placed = place_event(event, input.robot, config_, grid);
    if (!placed.cell) {
      ++report.off_grid_events;
      ++off_grid_events_;
      continue;
    }
    model_->on_event({event.type, *placed.cell, input.now, placed.robot, placed.position, event.time});
    raised_this_tick_.push_back(*placed.cell);
    tried(*placed.cell, input.now);
  }

  // Algorithm 2: a pass with nothing happening in the robot's cell when it has just entered it or the hour
  // has changed.
  const std::optional<CellIndex> cell = grid.cell_of(input.robot.p_W);
  const std::int64_t hour = input.now.absolute_hour();
  const bool moved_on = cell != previous_cell_ || hour != previous_hour_;
  if (!cell) report.robot_off_grid = true;
  if (pass_ == PassTiming::kEnter) {
    if (cell && moved_on && !raised_now(*cell)) {
      model_->on_pass({*cell, input.now, input.robot});
      tried(*cell, input.now);
    }
  } else {
    judge_visit(input, cell, moved_on);
  }
  previous_cell_ = cell;
  previous_hour_ = hour;

  report.increases = static_cast<int>(model_->reported(UpdateKind::kIncrease) - increases);
  report.decreases = static_cast<int>(model_->reported(UpdateKind::kDecrease) - decreases);
  report.erased_cells = static_cast<int>(model_->reported(UpdateKind::kErase) - erases);
  return report;
}

// A visit ends when the robot moves to another cell or the hour changes; it was a trial without the US if
// no event was placed in its cell meanwhile, and counts at its last tick, in its own hour.
void ConditioningUnit::judge_visit(const TickInput& input, std::optional<CellIndex> cell, bool moved_on) {
  // This tick's events happened during the last second, in the visit that it ends too.
  if (visit_) visit_->hurt = visit_->hurt || raised_now(visit_->cell);
  if (moved_on) {
    if (visit_ && !visit_->hurt) {
      model_->on_pass({visit_->cell, visit_->last, visit_->robot});
      tried(visit_->cell, visit_->last);
    }
    visit_.reset();
    if (cell) visit_ = Visit{*cell, raised_now(*cell), input.now, input.robot};
  } else if (visit_) {
    visit_->last = input.now;
    visit_->robot = input.robot;
  }
}

void ConditioningUnit::tried(CellIndex cell, const WeekTime& time) {
  if (explore_.after_s <= 0.0) return;
  const std::int64_t linear = model_->grid().linear(cell);
  const double t = time.absolute_seconds();
  tried_at_hour_[linear * kHoursPerDay + time.hour()] = t;
  tried_[linear] = t;
}

CostMap ConditioningUnit::cost_map(const WeekTime& now) const {
  CostMap map = model_->cost_map(now);
  // The oracle does not learn, so there is nothing to try again.
  if (explore_.after_s <= 0.0 || model_->kind() == ModelKind::kOracle) return map;
  const double t = now.absolute_seconds();
  const auto last_try = [&](CellIndex cell) -> std::optional<double> {
    const std::int64_t linear = model_->grid().linear(cell);
    if (const auto it = tried_at_hour_.find(linear * kHoursPerDay + now.hour()); it != tried_at_hour_.end())
      return it->second;
    if (const auto it = tried_.find(linear); it != tried_.end()) return it->second;
    return first_tick_;  // a cell learned before this run (a loaded memory) counts from its start
  };
  for (CostCell& c : map.cells) {
    const std::optional<double> last = last_try(c.cell);
    if (last && t - *last >= explore_.after_s) c.v *= explore_.scale;
  }
  std::erase_if(map.cells, [](const CostCell& c) { return !(c.v > 0.0); });
  return map;
}

bool ConditioningUnit::raised_now(CellIndex cell) const {
  return std::find(raised_this_tick_.begin(), raised_this_tick_.end(), cell) != raised_this_tick_.end();
}

}  // namespace groundhog::conditioning
