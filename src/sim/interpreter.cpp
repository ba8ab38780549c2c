#include <cassert>
#include <cmath>
#include <limits>

#include <groundhog/sim/interpreter.h>

namespace groundhog::sim {

using conditioning::EventType;

namespace {

// The nearest range among the rays ahead that `skip` does not leave out; NaN when one of them is too near.
template <typename Skip>
double nearest_ahead(const DepthScan& scan, double half_angle, Skip skip) {
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < scan.range.size(); ++i) {
    if (std::abs(scan.angle[i]) > half_angle || skip(i)) continue;
    if (std::isnan(scan.range[i])) return std::numeric_limits<double>::quiet_NaN();
    nearest = std::min(nearest, scan.range[i]);
  }
  return nearest;
}

}  // namespace

double nearest_range_ahead(const DepthScan& scan, double half_angle) {
  return nearest_ahead(scan, half_angle, [](std::size_t) { return false; });
}

double nearest_unmapped_ahead(const DepthScan& scan, const DepthScan& mapped, double half_angle,
                              double tolerance) {
  assert(scan.range.size() == mapped.range.size());
  return nearest_ahead(scan, half_angle, [&](std::size_t i) {
    const double r = scan.range[i];
    const double m = mapped.range[i];
    // Alike: both too near, both beyond reach, or within the tolerance.
    return (std::isnan(r) && std::isnan(m)) || (std::isinf(r) && std::isinf(m)) ||
           std::abs(r - m) <= tolerance;
  });
}

void Interpreter::raise(EventType type, const SensorFrame& frame,
                        std::vector<conditioning::Event>& out) const {
  out.push_back({type, frame.pose, frame.time});
}

void Interpreter::interpret(const SensorFrame& frame, std::vector<conditioning::Event>& out) {
  constexpr std::array<EventType, kBumperCount> kHits = {EventType::kHitLeft, EventType::kHitFront,
                                                         EventType::kHitRight};
  // A press raises its event when the switch was released long enough before; a release is noted.
  const auto edge = [&](bool now, bool& was, double& released, EventType type) {
    if (now && !was && frame.t - released >= config_.bump_rearm_time) raise(type, frame, out);
    if (!now && was) released = frame.t;
    was = now;
  };
  for (int i = 0; i < kBumperCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    edge(frame.bumpers[k], bumpers_[k], bumper_released_[k], kHits[k]);
  }
  edge(frame.wheels_dropped[0] || frame.wheels_dropped[1], dropped_, drop_released_, EventType::kDanger);
  if (frame.depth != nullptr) interpret_depth(frame, out);
}

void Interpreter::interpret_depth(const SensorFrame& frame, std::vector<conditioning::Event>& out) {
  // The reflexes slow down for anything ahead; the rules may look only at what the map does not show.
  nearest_ahead_ = nearest_range_ahead(*frame.depth, config_.ahead_half_angle);
  const double range = frame.mapped != nullptr
                           ? nearest_unmapped_ahead(*frame.depth, *frame.mapped, config_.ahead_half_angle,
                                                    config_.mapped_tolerance)
                           : nearest_ahead_;
  bool approach = false;
  bool approached = false;
  const bool measurable = std::isfinite(range);
  if (measurable && previous_range_ && std::isfinite(*previous_range_) &&
      std::abs(frame.velocity.omega) <= config_.max_turn_rate) {
    const double dt = frame.t - previous_time_;
    const double change = *previous_range_ - range;
    if (dt > 0.0 && std::abs(change) <= config_.max_jump) {
      const double closing = change / dt;                  // [m/s], positive when it comes closer
      const double own = std::max(0.0, frame.velocity.v);  // what the robot's own motion explains
      approach = range < config_.approach_distance && frame.velocity.v >= config_.approach_min_speed &&
                 closing > 0.0 && closing <= own + config_.approach_tolerance;
      approached = range < config_.approached_distance && closing - own >= config_.approached_margin;
    }
  }
  if (!std::isnan(range)) {  // nearer than the minimum range: keep the last measurement
    previous_range_ = range;
    previous_time_ = frame.t;
  }

  // Each rule fires once its condition has held for a few scans, and again only after a quiet spell.
  const auto edge = [&](bool condition, int& streak, bool& armed, double& last_true, EventType type) {
    streak = condition ? streak + 1 : 0;
    if (condition) {
      if (armed && streak >= config_.consecutive_scans) {
        raise(type, frame, out);
        armed = false;
      }
      last_true = frame.t;
    } else if (!armed && frame.t - last_true >= config_.rearm_time) {
      armed = true;
    }
  };
  if (config_.approach_events) {
    edge(approach, approach_streak_, approach_armed_, approach_last_true_, EventType::kApproach);
  }
  if (config_.approached_events) {
    edge(approached, approached_streak_, approached_armed_, approached_last_true_, EventType::kApproached);
  }
}

ConfigProblem find_problem(const InterpreterConfig& c) {
  return std::move(ConfigCheck()
                       .in(c.consecutive_scans, "consecutive_scans", 1, 100)
                       .positive(c.approach_distance, "approach_distance", 100.0)
                       .in(c.approach_min_speed, "approach_min_speed", 0.0, 10.0)
                       .in(c.approach_tolerance, "approach_tolerance", 0.0, 10.0)
                       .positive(c.approached_distance, "approached_distance", 100.0)
                       .positive(c.approached_margin, "approached_margin", 100.0)
                       .in(c.rearm_time, "rearm_time", 0.0, 3600.0)
                       .degrees_in(c.max_turn_rate, "max_turn_rate_deg", 0.0, 36000.0, true)
                       .positive(c.max_jump, "max_jump", 100.0)
                       .degrees_in(c.ahead_half_angle, "ahead_half_angle_deg", 0.0, 180.0)
                       .in(c.mapped_tolerance, "mapped_tolerance", 0.0, 10.0)
                       .in(c.bump_rearm_time, "bump_rearm_time", 0.0, 3600.0))
      .problem();
}

}  // namespace groundhog::sim
