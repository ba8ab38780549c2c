// One drive recorded, then timed at five depths in interleaved repetitions: the full step (DriveLoop),
// Simulation::step, World::step, bare Box2D with the bodies World holds, and bare Box2D with a body for
// every person.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "bench_scenes.h"
#include "drive_loop.h"

namespace groundhog::bench {

/// kFullExact is the full step with world.skip_free_steps off (Box2D stepping every step); kBox2D holds the
/// bodies World holds each step (the anchor of the ratios); kBox2DAll one for everyone.
enum Level { kFull, kSimulation, kWorld, kBox2D, kBox2DAll, kFullExact, kLevelCount };
const char* level_name(Level level);

struct Comparison {
  std::string name;
  Recording recording;
  std::size_t steps = 0;
  /// [s] for each level and repetition, of steps 1 to steps - 1 (the first is part of building the world);
  /// empty for a level left out.
  std::array<std::vector<double>, kLevelCount> seconds;
  /// The same in CPU time of the thread [s].
  std::array<std::vector<double>, kLevelCount> cpu_seconds;
  /// [m] how far each replay's robot ends from the recorded drive's (0: the same motion, bit for bit).
  std::array<double, kLevelCount> deviation{};
  std::int64_t plans = 0;
  std::int64_t events = 0;
  std::int64_t arrivals = 0;
  int static_fixtures = 0;
  double free_share = 0.0;     ///< of the full step's, those taken without b2World::Step
  double setup_seconds = 0.0;  ///< building the first DriveLoop (world, planner) and its first step [s]

  /// Median over the repetitions of one step [s], in wall and in CPU time.
  double step_seconds(Level level) const;
  double cpu_step_seconds(Level level) const;
  /// Median over the repetitions of the ratio level / `anchor` within each, in wall or CPU time.
  double ratio(Level level, Level anchor = kBox2D) const;
  double cpu_ratio(Level level, Level anchor = kBox2D) const;
};

/// Records `steps` steps of the task's drive, then times `repetitions` rounds of the chosen levels, each
/// round running them in a rotating order, after one warm-up round that is not counted when `warm_up`.
/// Every level is timed over the same steps, 1 to steps - 1, on a freshly built world.
Comparison compare(const DriveTask& task, std::size_t steps, int repetitions,
                   const std::vector<Level>& levels = {kFull, kSimulation, kWorld, kBox2D, kBox2DAll,
                                                       kFullExact},
                   bool warm_up = true);

/// Median over the repetitions of (sum over the comparisons of a level's time) / (sum of the anchor's).
double pooled_ratio(std::span<const Comparison> comparisons, Level level, bool cpu = false,
                    Level anchor = kBox2D);

}  // namespace groundhog::bench
