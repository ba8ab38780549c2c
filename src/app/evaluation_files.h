#pragma once

#include <filesystem>

#include <groundhog/mission/evaluation.h>

namespace groundhog::app {

/// Writes evaluation.csv (a row per completed day), harms.csv (a row per calendar object) and
/// evaluation.json (the run's totals) into `folder`, each atomically (docs/evaluation.md).
void write_evaluation(const std::filesystem::path& folder, const mission::RunEvaluation& evaluation,
                      bool interrupted);

}  // namespace groundhog::app
