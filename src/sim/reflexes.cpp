#include <algorithm>
#include <cmath>

#include <groundhog/sim/reflexes.h>

namespace groundhog::sim {

using conditioning::EventType;

void Reflexes::react(std::span<const conditioning::Event> events, const Pose2& pose, double t,
                     bool left_is_freer) {
  bool danger = false;
  bool hit = false;
  double turn = 0.0;
  for (const conditioning::Event& event : events) {
    switch (event.type) {
      case EventType::kDanger:
        danger = true;
        break;
      case EventType::kHitLeft:
        hit = true;
        turn = -config_.turn_angle;  // turn away from the hit side
        break;
      case EventType::kHitRight:
        hit = true;
        turn = config_.turn_angle;
        break;
      case EventType::kHitFront:
        hit = true;
        turn = left_is_freer ? config_.turn_angle : -config_.turn_angle;
        break;
      case EventType::kApproach:
      case EventType::kApproached:
        break;
    }
  }
  if (!danger && !hit) return;
  phase_ = Phase::kBackOff;
  phase_start_ = pose;
  started_at_ = t;
  back_off_ = danger ? config_.danger_back_off_distance : config_.back_off_distance;
  turn_ = danger ? 0.0 : turn;
}

DriveCommand Reflexes::command(const DriveCommand& wanted, const Pose2& pose, double t,
                               double nearest_ahead) {
  if (phase_ != Phase::kIdle && t - started_at_ > config_.timeout) {
    phase_ = Phase::kIdle;
    finished_ = true;
  }
  if (phase_ == Phase::kBackOff) {
    if ((pose.p_W - phase_start_.p_W).norm() < back_off_) return {-config_.back_off_speed, 0.0};
    phase_ = turn_ != 0.0 ? Phase::kTurn : Phase::kIdle;
    finished_ = phase_ == Phase::kIdle;
    phase_start_ = pose;
  }
  if (phase_ == Phase::kTurn) {
    const double turned = wrap_angle(pose.theta - phase_start_.theta);
    if (std::abs(turned) < std::abs(turn_)) return {0.0, std::copysign(config_.turn_rate, turn_)};
    phase_ = Phase::kIdle;
    finished_ = true;
  }

  // Slow down near something ahead; nearer than the sensor's minimum range, keep creeping.
  if (!std::isnan(nearest_ahead)) near_ = nearest_ahead < config_.slow_distance;
  DriveCommand out = wanted;
  if (near_ && out.v > config_.creep_speed) {
    double limit = config_.creep_speed;
    if (!std::isnan(nearest_ahead)) {
      const double k = std::clamp(
          (nearest_ahead - config_.stop_distance) / (config_.slow_distance - config_.stop_distance), 0.0,
          1.0);
      limit = config_.creep_speed + k * (wanted.v - config_.creep_speed);
    }
    out.v = std::min(out.v, limit);
  }
  return out;
}

ConfigProblem find_problem(const ReflexConfig& c) {
  return std::move(ConfigCheck()
                       .in(c.back_off_distance, "back_off_distance", 0.0, 5.0)
                       .in(c.danger_back_off_distance, "danger_back_off_distance", 0.0, 5.0)
                       .positive(c.back_off_speed, "back_off_speed", 10.0)
                       .degrees_in(c.turn_angle, "turn_angle_deg", 0.0, 180.0)
                       .degrees_in(c.turn_rate, "turn_rate_deg", 0.0, 3600.0, true)
                       .in(c.slow_distance, "slow_distance", 0.0, 100.0)
                       .in(c.stop_distance, "stop_distance", 0.0, 100.0)
                       .that(c.stop_distance < c.slow_distance || c.slow_distance == 0.0, &c.stop_distance,
                             "stop_distance", "stop_distance must be below slow_distance")
                       .in(c.creep_speed, "creep_speed", 0.0, 10.0)
                       .positive(c.timeout, "timeout", 86400.0))
      .problem();
}

}  // namespace groundhog::sim
