#pragma once

#include <memory>

#include <groundhog/conditioning/ground_truth.h>
#include <groundhog/mission/run_config.h>

namespace groundhog::mission {

/// The calendar's truth of a run's world on its conditioning grid, for the robot's radius: each box at its
/// placements (every one of them when it moves on a trigger, since which it is at a moment depends on the
/// run) in its window, each hazard in its window, each crowd flow's route grown by its lateral spread and a
/// person's radius, each replay's people where the recording puts them within its region, in their windows.
conditioning::GroundTruth calendar_truth(const RunConfig& config);
/// What the run's model reads of the calendar's truth: all of it for the oracle, nothing for the others.
std::shared_ptr<const conditioning::GroundTruth> model_truth(const RunConfig& config);

}  // namespace groundhog::mission
