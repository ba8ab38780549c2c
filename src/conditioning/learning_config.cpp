#include <groundhog/conditioning/learning_config.h>

namespace groundhog::conditioning {

ConfigProblem find_problem(const LearningConfig& c) {
  ConfigCheck check;
  check.in(c.refractory_s, "rescorla_wagner.refractory_s", 0.0, 7.0 * kSecondsPerDay);
  return std::move(check).problem();
}

}  // namespace groundhog::conditioning
