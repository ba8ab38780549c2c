// Learns one hit through the installed library and prints its memory; checks a crowd config with the plain
// world types.
#include <cstdio>
#include <vector>

#include <groundhog/conditioning/conditioning_unit.h>
#include <groundhog/conditioning/rescorla_wagner_model.h>
#include <groundhog/core/version.h>
#include <groundhog/io/model_file.h>
#include <groundhog/sim/crowd_config.h>

int main() {
  using namespace groundhog::conditioning;
  const ConditioningConfig config;
  ConditioningUnit unit(config, Memory(Grid({0.0, 0.0}, 0.4, 10, 10), config.keying));
  const groundhog::Pose2 robot(1.0, 1.0, 0.0);
  const groundhog::WeekTime noon{0, groundhog::Weekday::kMonday, 12 * groundhog::kSecondsPerHour};
  const std::vector<Event> events = {{EventType::kHitFront, robot, noon}};
  unit.tick({noon, robot, events});
  std::printf("groundhog %s\n%s", groundhog::kVersion, groundhog::io::format_model(unit.model()).c_str());
  const bool routeless = groundhog::sim::find_problem(groundhog::sim::CrowdFlowConfig{}).message() ==
                         "route: must have at least two points";
  return memory_of(unit.model()).v(12, {3, 2}) == 30.0 && routeless ? 0 : 1;
}
