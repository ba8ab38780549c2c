#include <cmath>

#include <groundhog/conditioning/conditioning_config.h>
#include <groundhog/conditioning/memory.h>

namespace groundhog::conditioning {

std::string find_problem(const ConditioningConfig& c) {
  if (!(c.alpha > 0.0 && c.alpha <= 1.0)) return "alpha must be in (0, 1]";
  // V is stored in 0..100 (docs/memory-format.md).
  if (!(c.lambda_absent >= 0.0 && c.lambda_absent < c.lambda_present && c.lambda_present <= 100.0))
    return "lambda values must satisfy 0 <= lambda_absent < lambda_present <= 100";
  for (EventType type : kAllEventTypes) {
    const std::string name(event_name(type));
    if (!(c.beta_of(type) > 0.0 && c.beta_of(type) <= 1.0)) return "beta." + name + " must be in (0, 1]";
    if (!std::isfinite(c.angle_of(type))) return "angle." + name + " must be finite";
  }
  if (!(std::isfinite(c.event_distance) && c.event_distance >= 0.0)) return "event_distance must be >= 0";
  if (!(c.erase_below >= c.lambda_absent && c.erase_below < c.lambda_present))
    return "erase_below must lie between lambda_absent and lambda_present";
  if (c.max_entries_per_type < 1 || c.max_entries_per_type * kEventTypeCount > CellState::kCapacity)
    return "max_entries_per_type must be 1 or 2";
  return {};
}

}  // namespace groundhog::conditioning
