#pragma once

#include <cstdint>
#include <unordered_map>

#include <groundhog/conditioning/conditioning_config.h>
#include <groundhog/conditioning/learning_model.h>
#include <groundhog/conditioning/memory.h>

namespace groundhog::conditioning {

/// The thesis's rule (4.2-4.5): one cue a cell and hour layer; an event raises its V towards
/// lambda_present by beta (Algorithm 1), a pass lowers it towards lambda_absent once for every entry stored
/// (Algorithm 2), and a cell that falls below erase_below is forgotten. Reports increase, decrease and
/// erase rows.
class RescorlaWagnerModel final : public LearningModel {
 public:
  /// The configuration must be sound and the memory's keying the config's. `refractory_s` [s]: a second
  /// event of one type in one cell within that time of the last one counted is not counted (0: all are).
  RescorlaWagnerModel(const ConditioningConfig& config, Memory memory, double refractory_s = 0.0);

  ModelKind kind() const override { return ModelKind::kRescorlaWagner; }
  void on_event(const ModelEvent& event) override;
  void on_pass(const ModelPass& pass) override;
  CostMap cost_map(const WeekTime& when) const override;
  std::int64_t map_key(const WeekTime& when) const override { return memory_.layer_of(when); }
  std::size_t stored_count() const override { return memory_.cell_count(); }

  const Memory& memory() const { return memory_; }
  const ConditioningConfig& config() const { return config_; }

 private:
  Update change(UpdateKind kind, const WeekTime& time, int layer, CellIndex cell) const;
  // Whether the refractory time forbids counting the event, and if not, remembers it as counted.
  bool refractory(const ModelEvent& event);

  ConditioningConfig config_;
  Memory memory_;
  double refractory_s_;
  std::unordered_map<std::int64_t, double> last_counted_;  // by linear cell * types + type: [s] absolute
};

/// The memory of a model that is the thesis's rule (which it must be).
const Memory& memory_of(const LearningModel& model);

/// A layer of a memory as a cost map, described as the thesis's V-maps are.
CostMap layer_cost_map(const Memory& memory, int layer);

}  // namespace groundhog::conditioning
