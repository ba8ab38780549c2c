#pragma once

#include <array>
#include <string_view>

namespace groundhog::app::run_files {

// The names of what a run writes at the top of its folder (docs/outputs.md), for the writers and for the
// check that a folder about to be replaced holds nothing else.
inline constexpr std::string_view kUpdates = "updates.csv";
inline constexpr std::string_view kEvents = "events.csv";
inline constexpr std::string_view kErrands = "errands.csv";
inline constexpr std::string_view kDays = "days.csv";
inline constexpr std::string_view kSummary = "summary.json";
inline constexpr std::string_view kResolvedScenario = "resolved_scenario.yaml";
inline constexpr std::string_view kMemory = "memory.txt";
inline constexpr std::string_view kLearningCurve = "days.png";
inline constexpr std::string_view kEvaluationDays = "evaluation.csv";
inline constexpr std::string_view kHarms = "harms.csv";
inline constexpr std::string_view kEvaluation = "evaluation.json";
inline constexpr std::string_view kTrajectory = "trajectory.csv";  // with outputs.trajectory
inline constexpr std::string_view kReport = "report.html";
inline constexpr std::array<std::string_view, 13> kAll = {
    kUpdates,       kEvents,         kErrands, kDays,       kSummary,    kMemory, kResolvedScenario,
    kLearningCurve, kEvaluationDays, kHarms,   kEvaluation, kTrajectory, kReport};
// The folder of V-maps, and a time-lapse's name: "day" + its 1-based day + ".mp4".
inline constexpr std::string_view kVMaps = "vmaps";
inline constexpr std::string_view kTimeLapsePrefix = "day";
inline constexpr std::string_view kTimeLapseSuffix = ".mp4";
// What `groundhog trace` writes into a run's folder by default: "trace_cell_X_Y" or "trace_cell_X_Y_hHH",
// then ".csv" and ".png". A run replacing the folder takes them with it: they were of the run replaced.
inline constexpr std::string_view kTracePrefix = "trace_cell_";

}  // namespace groundhog::app::run_files
