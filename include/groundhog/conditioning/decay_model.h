#pragma once

#include <cstdint>
#include <map>
#include <set>

#include <groundhog/conditioning/conditioning_config.h>
#include <groundhog/conditioning/learning_config.h>
#include <groundhog/conditioning/learning_model.h>

namespace groundhog::conditioning {

/// STVL's decaying layer: one V a cell at every hour, raised by an event towards lambda_present from its
/// decayed value and falling with time whether or not the cell is passed; passes do nothing. A cell whose V
/// has fallen below erase_below costs nothing from then on and is forgotten, with an erase row, at the first
/// tick of the next hour (or before an event raises it again). Its cost changes continuously: map_key is the
/// absolute hour, and the planner sees the map of the moment it last asked.
class DecayModel final : public LearningModel {
 public:
  /// V0 [lambda_absent, lambda_present] at t0 [s since midnight of day 0]: what an event left.
  struct Trace {
    double v0 = 0.0;
    double t0 = 0.0;
    friend bool operator==(const Trace&, const Trace&) = default;
  };

  /// Both configurations must be sound.
  DecayModel(const ConditioningConfig& config, const DecayConfig& decay, const Grid& grid);

  ModelKind kind() const override { return ModelKind::kDecay; }
  void on_event(const ModelEvent& event) override;
  void on_pass(const ModelPass& pass) override;
  void on_time(const WeekTime& now) override;
  CostMap cost_map(const WeekTime& when) const override;
  std::int64_t map_key(const WeekTime& when) const override { return when.absolute_hour(); }
  std::size_t stored_count() const override { return traces_.size(); }

  /// V of a trace at t [s since midnight of day 0]; V0 before t0 (no growth backwards).
  double value_at(const Trace& trace, double t) const;
  /// V of a cell at a moment: lambda_absent once it has fallen below erase_below.
  double v(CellIndex cell, const WeekTime& when) const;
  /// The traces by linear cell index, so in row-major order.
  const std::map<std::int64_t, Trace>& traces() const { return traces_; }
  /// Sets a cell's trace, for loading; the cell must be on the grid and v0 in range.
  void restore(CellIndex cell, Trace trace);

 private:
  // V at t, or lambda_absent for a cell that counts as forgotten.
  double live_value(const Trace& trace, double t) const;
  void forget(std::map<std::int64_t, Trace>::iterator it, const WeekTime& when, double v);

  ConditioningConfig config_;
  DecayConfig decay_;
  std::map<std::int64_t, Trace> traces_;
  std::int64_t swept_hour_ = -1;  // the absolute hour whose forgotten cells have been erased
  Pose2 last_robot_;              // the last pose the model was told of, for erase rows
};

/// STVL's persistent mode: an event marks its cell for good at lambda_present, at every hour; passes do
/// nothing. One increase row a cell marked; later events in a marked cell change nothing and report none.
class PermanentModel final : public LearningModel {
 public:
  /// The configuration must be sound.
  PermanentModel(const ConditioningConfig& config, const Grid& grid);

  ModelKind kind() const override { return ModelKind::kPermanent; }
  void on_event(const ModelEvent& event) override;
  void on_pass(const ModelPass& pass) override { static_cast<void>(pass); }
  CostMap cost_map(const WeekTime& when) const override;
  /// The map changes only when a cell is marked.
  std::int64_t map_key(const WeekTime& when) const override {
    static_cast<void>(when);
    return 0;
  }
  std::size_t stored_count() const override { return marked_.size(); }

  /// The marked cells by linear index, so in row-major order.
  const std::set<std::int64_t>& marked() const { return marked_; }
  /// Marks a cell, for loading; false if it was marked already.
  bool restore(CellIndex cell);

 private:
  ConditioningConfig config_;
  std::set<std::int64_t> marked_;
};

}  // namespace groundhog::conditioning
