#pragma once

#include <memory>

#include <groundhog/conditioning/ground_truth.h>
#include <groundhog/conditioning/learning_model.h>

namespace groundhog::conditioning {

/// Knows without learning: the cost of a cell in an hour is lambda_present where the calendar's truth puts
/// harm at some moment of that hour, else 0 — the bound no learner can beat. It reports no updates.
class OracleModel final : public LearningModel {
 public:
  OracleModel(std::shared_ptr<const GroundTruth> truth, double lambda_present);

  ModelKind kind() const override { return ModelKind::kOracle; }
  void on_event(const ModelEvent&) override {}
  void on_pass(const ModelPass&) override {}
  CostMap cost_map(const WeekTime& when) const override;
  std::int64_t map_key(const WeekTime& when) const override {
    return static_cast<std::int64_t>(when.weekday) * kHoursPerDay + when.hour();
  }
  std::size_t stored_count() const override { return 0; }

 private:
  std::shared_ptr<const GroundTruth> truth_;
  double lambda_present_;
};

}  // namespace groundhog::conditioning
