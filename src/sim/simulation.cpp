#include <cmath>

#include <groundhog/core/random.h>
#include <groundhog/sim/simulation.h>

namespace groundhog::sim {

Simulation::Simulation(const SimulationConfig& config, std::uint64_t seed, WorkCalendar calendar,
                       double start_time)
    : config_(config),
      world_(config.world, config.robot, seed, calendar, start_time, config.time_step),
      odometry_(config.robot.odometry, mix_seed(seed ^ 0x6F646F6Dull), config.robot.start),
      interpreter_(config.interpreter),
      reflexes_(config.reflexes),
      next_scan_(start_time) {}

void Simulation::step(const DriveCommand& wanted) {
  const double t = world_.time();
  const DriveCommand command = reflexes_.command(wanted, odometry_.pose(), t, interpreter_.nearest_ahead());
  world_.step(command);
  odometry_.update(world_.robot_pose());

  SensorFrame frame;
  frame.t = world_.time();
  frame.time = world_.now();
  frame.pose = odometry_.pose();
  frame.velocity = world_.robot_velocity();
  frame.bumpers = world_.bumpers();
  frame.wheels_dropped = world_.wheels_over_hazard();
  // A scan is due every 1/rate seconds; the half step absorbs rounding of the step count.
  if (frame.t + 0.5 * config_.time_step >= next_scan_) {
    world_.scan_depth(scan_);
    frame.depth = &scan_;
    next_scan_ += 1.0 / config_.robot.depth.rate;
  }
  events_.clear();
  interpreter_.interpret(frame, events_);
  if (!events_.empty()) reflexes_.react(events_, odometry_.pose(), frame.t, left_is_freer());
}

void Simulation::skip_to(double t) {
  world_.skip_to(t);
  odometry_.update(world_.robot_pose());
  next_scan_ = t;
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

}  // namespace groundhog::sim
