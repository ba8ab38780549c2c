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
  char what[64];
  std::snprintf(what, sizeof what, "the calendar's truth (%s %02d:00-%02d:00)",
                std::string(weekday_name(when.weekday)).c_str(), map.hour, map.hour + 1);
  map.what = what;
  return map;
}

}  // namespace groundhog::conditioning
