#pragma once

#include <memory>

#include <groundhog/conditioning/conditioning_config.h>
#include <groundhog/conditioning/grid.h>
#include <groundhog/conditioning/ground_truth.h>
#include <groundhog/conditioning/learning_config.h>
#include <groundhog/conditioning/learning_model.h>

namespace groundhog::conditioning {

/// A model of the configured kind with nothing learned yet, on `grid`. Both configurations must be sound.
/// For learning.model none (nothing is learned, conditioning.enabled: false) it is the thesis's rule, which
/// a run then neither tells nor asks: what it holds passes through unchanged.
/// The oracle needs the calendar's truth, on the same grid; no other model reads it.
std::unique_ptr<LearningModel> make_model(const LearningConfig& learning, const ConditioningConfig& config,
                                          const Grid& grid,
                                          std::shared_ptr<const GroundTruth> truth = nullptr);

}  // namespace groundhog::conditioning
