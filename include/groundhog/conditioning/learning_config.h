#pragma once

#include <groundhog/conditioning/conditioning_config.h>
#include <groundhog/conditioning/learning_model.h>
#include <groundhog/core/config_problem.h>

namespace groundhog::conditioning {

/// When a pass with nothing happening counts as a trial, for the models that learn from passes.
enum class PassTiming {
  kEnter,  ///< on entering the cell, or sitting in it when the hour changes (the thesis's Algorithm 2)
  kLeave,  ///< on leaving it (or at the hour's end) when no event was placed in it during the visit
};

/// Which model remembers, and the options every model shares; the thesis's rule and placement stay in
/// ConditioningConfig.
struct LearningConfig {
  ModelKind model = ModelKind::kRescorlaWagner;
  PassTiming pass = PassTiming::kEnter;
  /// rescorla_wagner: a second event of one type in one cell within this time of the first counted is
  /// not counted again (the thesis's future work, 6); 0 counts every event [s].
  double refractory_s = 0.0;
};

/// The first thing wrong with the learning options, or none.
ConfigProblem find_problem(const LearningConfig& config);

}  // namespace groundhog::conditioning
