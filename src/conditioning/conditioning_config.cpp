#include <groundhog/conditioning/conditioning_config.h>
#include <groundhog/conditioning/memory.h>

namespace groundhog::conditioning {

ConfigProblem find_problem(const ConditioningConfig& c) {
  ConfigCheck check;
  check
      .in(c.alpha, "alpha", 0.0, 1.0, true)
      // V is stored in 0..100 (docs/memory-format.md).
      .in(c.lambda_present, "lambda_present", 0.0, 100.0)
      .in(c.lambda_absent, "lambda_absent", 0.0, 100.0)
      .that(c.lambda_absent < c.lambda_present, &c.lambda_absent, "lambda_absent",
            "lambda values must satisfy 0 <= lambda_absent < lambda_present <= 100");
  for (EventType type : kAllEventTypes) {
    const std::string name(event_name(type));
    check.in(c.beta[index_of(type)], "beta." + name, 0.0, 1.0, true)
        .degrees_in(c.angle[index_of(type)], "angle_deg." + name, -360.0, 360.0);
  }
  check.in(c.event_distance, "event_distance", 0.0, 10.0)
      .in(c.erase_below, "erase_below", 0.0, 100.0)
      .that(c.erase_below >= c.lambda_absent && c.erase_below < c.lambda_present, &c.erase_below,
            "erase_below", "erase_below must lie between lambda_absent and lambda_present")
      .in(c.max_entries_per_type, "max_entries_per_type", 1, CellState::kCapacity / kEventTypeCount);
  return std::move(check).problem();
}

}  // namespace groundhog::conditioning
