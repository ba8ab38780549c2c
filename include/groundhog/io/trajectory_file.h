#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <groundhog/core/config_problem.h>
#include <groundhog/sim/crowd_config.h>

namespace groundhog::io {

/// How frame ids of an ETH/UCY file map to time: ids step by `frame_step`, one step lasts `frame_period`.
struct TrajectoryTiming {
  int frame_step = 10;
  double frame_period = 0.4;  ///< [s]
};

/// The first thing wrong with a timing (a step of 1..10^6 frames, a period of 1 ms to an hour), or none.
ConfigProblem find_problem(const TrajectoryTiming& timing);

/// Reads a trajectory file in the ETH/UCY format: one row per sample, `frame ped x y` separated by tabs or
/// spaces, no header, x and y in metres. Tracks come out sorted by pedestrian id, samples by time; time 0 is
/// the first frame of the file. Throws InputError "source:line: ..." on a bad row (wrong column count, not
/// a number, not finite, a repeated frame of one pedestrian) or an empty file.
std::vector<sim::PedestrianTrack> parse_trajectories(const std::string& text, const std::string& source,
                                                     const TrajectoryTiming& timing = {});
std::vector<sim::PedestrianTrack> load_trajectories(const std::filesystem::path& path,
                                                    const TrajectoryTiming& timing = {});

}  // namespace groundhog::io
