#include "comparison.h"

#include <algorithm>

#include "bench_util.h"

namespace groundhog::bench {
namespace {

// BareBox2D with a body for everyone present.
struct BareBox2DAll : BareBox2D {
  BareBox2DAll(const DriveTask& task, const Recording& recording)
      : BareBox2D(task, recording, PersonBodies::kEveryone) {}
};

// DriveLoop::step takes no step index.
struct FullStepper {
  explicit FullStepper(const DriveTask& task, const Recording&) : loop(task) {}
  void step(std::size_t) { loop.step(); }
  Pose2 pose() const { return loop.simulation().true_pose(); }
  DriveLoop loop;
};

DriveTask stepping_every_step(DriveTask task) {
  task.config.sim.world.skip_free_steps = false;
  return task;
}

// The full step with Box2D stepping every step.
struct ExactStepper : FullStepper {
  ExactStepper(const DriveTask& task, const Recording& recording)
      : FullStepper(stepping_every_step(task), recording) {}
};

// Times steps 1 to steps - 1 of a freshly built stepper. Neither building it nor its first step is timed:
// in the first step Box2D's broad phase pairs every fixture just created (a map's thousands of rectangles
// included) once, a cost of building the world rather than of stepping it.
struct Timing {
  double wall = 0.0;  // [s]
  double cpu = 0.0;   // [s]
};

template <typename Stepper>
Timing time_steps(const DriveTask& task, const Recording& recording, std::size_t steps, Pose2& end) {
  Stepper stepper(task, recording);
  stepper.step(0);
  const double cpu = thread_cpu_seconds();
  Stopwatch clock;
  for (std::size_t k = 1; k < steps; ++k) stepper.step(k);
  const Timing t{clock.seconds(), thread_cpu_seconds() - cpu};
  end = stepper.pose();
  return t;
}

}  // namespace

const char* level_name(Level level) {
  switch (level) {
    case kFull:
      return "full";
    case kSimulation:
      return "simulation";
    case kWorld:
      return "world";
    case kBox2DAll:
      return "box2d_all_bodies";
    case kFullExact:
      return "full_exact_steps";
    case kBox2D:
    case kLevelCount:
      break;
  }
  return "box2d";
}

double Comparison::step_seconds(Level level) const {
  return median(seconds[level]) / static_cast<double>(steps - 1);
}

double Comparison::cpu_step_seconds(Level level) const {
  return median(cpu_seconds[level]) / static_cast<double>(steps - 1);
}

double Comparison::ratio(Level level, Level anchor) const {
  return pooled_ratio({this, 1}, level, false, anchor);
}
double Comparison::cpu_ratio(Level level, Level anchor) const {
  return pooled_ratio({this, 1}, level, true, anchor);
}

Comparison compare(const DriveTask& task, std::size_t steps, int repetitions,
                   const std::vector<Level>& levels, bool warm_up) {
  Comparison c;
  c.name = task.name;
  c.steps = steps;
  {
    Stopwatch setup;
    DriveLoop loop(task);
    loop.start_recording(c.recording);
    loop.step(&c.recording);
    c.setup_seconds = setup.seconds();
    for (std::size_t k = 1; k < steps; ++k) loop.step(&c.recording);
    loop.finish_recording(c.recording);
    c.plans = loop.plans();
    c.events = loop.events();
    c.arrivals = loop.arrivals();
    c.free_share =
        static_cast<double>(loop.simulation().world().free_step_count()) / static_cast<double>(steps);
  }
  c.static_fixtures = BareBox2D(task, c.recording).static_fixtures();
  for (int rep = warm_up ? -1 : 0; rep < repetitions; ++rep) {
    for (std::size_t i = 0; i < levels.size(); ++i) {
      const Level level = levels[(i + static_cast<std::size_t>(std::max(rep, 0))) % levels.size()];
      Pose2 end;
      Timing t;
      switch (level) {
        case kFull:
          t = time_steps<FullStepper>(task, c.recording, steps, end);
          break;
        case kSimulation:
          t = time_steps<SimulationReplay>(task, c.recording, steps, end);
          break;
        case kWorld:
          t = time_steps<WorldReplay>(task, c.recording, steps, end);
          break;
        case kBox2DAll:
          t = time_steps<BareBox2DAll>(task, c.recording, steps, end);
          break;
        case kFullExact:
          t = time_steps<ExactStepper>(task, c.recording, steps, end);
          break;
        case kBox2D:
        case kLevelCount:
          t = time_steps<BareBox2D>(task, c.recording, steps, end);
          break;
      }
      c.deviation[level] = (end.p_W - c.recording.end_pose.p_W).norm();
      if (rep >= 0) {
        c.seconds[level].push_back(t.wall);
        c.cpu_seconds[level].push_back(t.cpu);
      }
    }
  }
  return c;
}

double pooled_ratio(std::span<const Comparison> comparisons, Level level, bool cpu, Level anchor) {
  std::vector<double> ratios;
  const std::size_t repetitions = comparisons.front().seconds[anchor].size();
  for (std::size_t rep = 0; rep < repetitions; ++rep) {
    double num = 0.0;
    double den = 0.0;
    for (const Comparison& c : comparisons) {
      const auto& t = cpu ? c.cpu_seconds : c.seconds;
      num += t[level][rep];
      den += t[anchor][rep];
    }
    ratios.push_back(num / den);
  }
  return median(ratios);
}

}  // namespace groundhog::bench
