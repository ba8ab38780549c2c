#include <cassert>
#include <cstdio>

#include <groundhog/conditioning/oracle_model.h>

namespace groundhog::conditioning {

OracleModel::OracleModel(std::shared_ptr<const GroundTruth> truth, double lambda_present)
    : LearningModel(truth->grid()), truth_(std::move(truth)), lambda_present_(lambda_present) {
  assert(lambda_present_ > 0.0);
}

CostMap OracleModel::cost_map(const WeekTime& when) const {
  CostMap map;
  map.grid = grid();
  map.hour = when.hour();
  map.weekday = when.weekday;
  for (const CellIndex& cell : truth_->cells_in_hour(when)) map.cells.push_back({cell, lambda_present_});
  map.what = "the calendar's truth (" + hours_text(map.hour, map.weekday) + ")";
  return map;
}

}  // namespace groundhog::conditioning
