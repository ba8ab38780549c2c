#pragma once

#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include <groundhog/conditioning/conditioning_config.h>
#include <groundhog/conditioning/learning_config.h>
#include <groundhog/conditioning/learning_model.h>

namespace groundhog::conditioning {

/// What a Pearce-Hall cue remembers: its associative strength and its associability.
struct AssociativeCue {
  double v = 0.0;      ///< lambda_absent..lambda_present
  double alpha = 1.0;  ///< associability, 0..1: the surprise of the last trials

  friend bool operator==(const AssociativeCue&, const AssociativeCue&) = default;
};

/// pearce_hall: one cue a cell and hour layer (as conditioning.keying), Pearce and Hall's associability
/// with the Rescorla-Wagner error. A trial moves V by S alpha (lambda - V), then sets alpha to
/// gamma |lambda - V_before| / lambda_present + (1 - gamma) alpha, so that a cue whose outcome changed learns
/// fast and a predictable one slowly. An event is a trial with lambda_present, a pass through a remembered
/// cell one with lambda_absent; a pass that leaves V below erase_below forgets the cue, its associability
/// with it. Reports increase, decrease and erase rows (docs/models.md).
class PearceHallModel final : public LearningModel {
 public:
  /// Both configurations must be sound.
  PearceHallModel(const PearceHallConfig& pearce_hall, const ConditioningConfig& config, const Grid& grid);

  ModelKind kind() const override { return ModelKind::kPearceHall; }
  void on_event(const ModelEvent& event) override;
  void on_pass(const ModelPass& pass) override;
  CostMap cost_map(const WeekTime& when) const override;
  std::int64_t map_key(const WeekTime& when) const override { return layer_of(when); }
  std::size_t stored_count() const override;

  const PearceHallConfig& pearce_hall() const { return pearce_hall_; }
  LayerKeying keying() const { return config_.keying; }
  /// 24 for hour-of-day keying, 120 for weekday-and-hour keying.
  int layer_count() const { return static_cast<int>(layers_.size()); }
  int layer_of(const WeekTime& time) const { return layer_of(time.weekday, time.hour()); }
  int layer_of(Weekday weekday, int hour) const;
  int hour_of_layer(int layer) const { return layer % kHoursPerDay; }
  Weekday weekday_of_layer(int layer) const { return static_cast<Weekday>(layer / kHoursPerDay); }

  /// A cue of a layer; nullptr when it is not stored.
  const AssociativeCue* find(int layer, CellIndex cell) const;
  /// Stores a cue, for a memory being read: the cell must be on the grid.
  void set(int layer, CellIndex cell, const AssociativeCue& cue);
  /// A layer's cues, row-major.
  std::vector<std::pair<CellIndex, AssociativeCue>> sorted_cues(int layer) const;

 private:
  using Layer = std::unordered_map<std::int64_t, AssociativeCue>;  // by the cell's linear index

  // One trial of a cue towards lambda; returns V before it.
  double trial(AssociativeCue& cue, double lambda) const;
  Update change(UpdateKind kind, const WeekTime& time, int layer, CellIndex cell) const;

  PearceHallConfig pearce_hall_;
  ConditioningConfig config_;
  std::vector<Layer> layers_;
};

}  // namespace groundhog::conditioning
