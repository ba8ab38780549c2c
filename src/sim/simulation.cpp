#include <cmath>

#include <groundhog/core/random.h>
#include <groundhog/sim/simulation.h>

namespace groundhog::sim {

Simulation::Simulation(const SimulationConfig& config, std::uint64_t seed, WorkCalendar calendar,
                       double start_time)
    : config_(config),
      world_(config.world, config.robot, seed, calendar, start_time, config.time_step),
      odometry_seed_(mix_seed(seed ^ 0x6F646F6Dull)),
      odometry_(config_.robot.odometry, odometry_seed_, config.robot.start),
      interpreter_(config.interpreter),
      reflexes_(config.reflexes) {
  skip_to(start_time);
}

SensorFrame Simulation::sense() const {
  SensorFrame frame;
  frame.t = world_.time();
  frame.time = world_.now();
  frame.pose = odometry_.pose();
  frame.velocity = world_.robot_velocity();
  frame.bumpers = world_.bumpers();
  frame.wheels_dropped = world_.wheels_over_hazard();
  return frame;
}

// A scan is due at each multiple of 1/rate: the first step at or after it (half a step early counts)
// takes it. Tying scans to the clock keeps them where they are whether the clock stepped or skipped.
double Simulation::scans_due_by(double t) const {
  return (t + 0.5 * config_.time_step) * config_.robot.depth.rate;
}

bool Simulation::scan_due(double t) const { return scans_due_by(t) >= static_cast<double>(next_scan_); }

void Simulation::interpret(SensorFrame& frame) {
  if (const double due = scans_due_by(frame.t); due >= static_cast<double>(next_scan_)) {
    const bool mapped = config_.interpreter.ignore_mapped;
    world_.scan_depth(scan_, mapped ? &mapped_ : nullptr);
    frame.depth = &scan_;
    if (mapped) frame.mapped = &mapped_;
    next_scan_ = static_cast<std::int64_t>(std::floor(due)) + 1;
  }
  interpreter_.interpret(frame, events_);
}

void Simulation::step(const DriveCommand& wanted) {
  const double t = world_.time();
  const DriveCommand command = reflexes_.command(wanted, odometry_.pose(), t, interpreter_.nearest_ahead());
  world_.step(command);
  after_motion();
}

int Simulation::run(const DriveCommand& wanted, int max_steps) {
  int steps = max_steps;
  for (int i = 1; i < steps; ++i) {
    if (scan_due(world_.time_after(i))) steps = i;  // the run ends with the scan
  }
  if (steps >= 2 && !reflexes_.active()) {
    // Idle reflexes only slow the robot by the last scan's nearest range: the same command all the run.
    const DriveCommand command =
        reflexes_.command(wanted, odometry_.pose(), world_.time(), interpreter_.nearest_ahead());
    if (const int taken = world_.run_free(command, steps); taken > 0) {
      after_motion();
      return taken;
    }
  }
  step(wanted);
  return 1;
}

// The odometry, the sensors, their events and the reflexes after the robot moved.
void Simulation::after_motion() {
  odometry_.update(world_.robot_pose());
  SensorFrame frame = sense();
  events_.clear();
  interpret(frame);
  if (!events_.empty()) reflexes_.react(events_, odometry_.pose(), frame.t, left_is_freer());
}

void Simulation::skip_to(double t) {
  world_.skip_to(t);
  odometry_.update(world_.robot_pose());
  // The sensors read the world as it is now, as they would have at the last scan before t.
  next_scan_ = static_cast<std::int64_t>(std::ceil(t * config_.robot.depth.rate - 1e-9));
  SensorFrame frame = sense();
  events_.clear();
  interpret(frame);
}

void Simulation::teleport(const Pose2& pose) {
  world_.set_robot_pose(pose);
  // A new stream each time, derived from the seed and the time, so that a run stays repeatable.
  odometry_ = Odometry(config_.robot.odometry,
                       mix_seed(odometry_seed_ ^ static_cast<std::uint64_t>(world_.time())), pose);
  events_.clear();
}

bool Simulation::left_is_freer() const {
  double left = 0.0;
  double right = 0.0;
  for (std::size_t i = 0; i < scan_.range.size(); ++i) {
    const double r =
        std::isfinite(scan_.range[i]) ? scan_.range[i] : (std::isnan(scan_.range[i]) ? 0.0 : 1e3);
    (scan_.angle[i] > 0.0 ? left : right) += r;
  }
  return left >= right;
}

ConfigProblem find_problem(const SimulationConfig& c) {
  ConfigCheck check;
  check.part(find_problem(c.world), "world").part(find_problem(c.robot), "robot");
  // A robot that starts inside something has no way anywhere: every trip would end no_path.
  if (!check.failed()) {
    const std::string blocked = what_blocks(c.world, c.robot.start.p_W, c.robot.radius);
    check.that(blocked.empty(), &c.robot.start, "robot.start", blocked);
  }
  return std::move(check.part(find_problem(c.interpreter), "interpreter")
                       .part(find_problem(c.reflexes), "reflexes")
                       .in(c.time_step, "time_step", kMinTimeStep, 0.1))
      .problem();
}

}  // namespace groundhog::sim
