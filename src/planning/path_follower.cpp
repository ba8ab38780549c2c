#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include <groundhog/planning/path_follower.h>

namespace groundhog::planning {
namespace {

// Shorter than this [m], a segment or a distance gives no direction.
constexpr double kTiny = 1e-9;
// The closest point is looked for up to this many lookaheads beyond the current segment, no further:
// a path that passes near itself must not make the robot skip the loop.
constexpr double kSearchLookaheads = 2.0;

// Where on segment ab the point closest to p lies, as a fraction of ab in [0, 1].
double closest_fraction(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  if (length2 < kTiny * kTiny) return 0.0;
  return std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
}

}  // namespace

ConfigProblem find_problem(const FollowerConfig& c) {
  return std::move(ConfigCheck()
                       .in(c.lookahead, "lookahead", 0.05, 10.0)
                       .in(c.max_speed, "max_speed", 0.01, 10.0)
                       .degrees_in(c.max_turn_rate, "max_turn_rate_deg", 1.0, 3600.0)
                       .in(c.goal_tolerance, "goal_tolerance", 0.01, 10.0)
                       .degrees_in(c.rotate_in_place, "rotate_in_place_deg", 1.0, 180.0)
                       .positive(c.approach_decel, "approach_decel", 100.0)
                       .in(c.min_speed_fraction, "min_speed_fraction", 0.0, 1.0, true))
      .problem();
}

PathFollower::PathFollower(const FollowerConfig& config) : config_(config) { assert(!find_problem(config)); }

void PathFollower::set_path(std::vector<Eigen::Vector2d> path) {
  path_ = std::move(path);
  arc_.assign(path_.size(), 0.0);
  for (std::size_t k = 1; k < path_.size(); ++k) arc_[k] = arc_[k - 1] + (path_[k] - path_[k - 1]).norm();
  progress_ = 0;
  reached_ = false;
}

sim::DriveCommand PathFollower::command(const Pose2& pose) {
  if (reached_ || path_.empty()) return {};
  const Eigen::Vector2d& p = pose.p_W;
  const std::size_t last = path_.size() - 1;

  // The closest point on the path, on the current segment or a little ahead.
  std::size_t segment = progress_;
  double fraction = 0.0;
  double best_d2 = std::numeric_limits<double>::infinity();
  const double window = arc_[std::min(progress_ + 1, last)] + kSearchLookaheads * config_.lookahead;
  for (std::size_t s = progress_; s < last && arc_[s] <= window; ++s) {
    const double t = closest_fraction(p, path_[s], path_[s + 1]);
    const double d2 = (path_[s] + t * (path_[s + 1] - path_[s]) - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      segment = s;
      fraction = t;
    }
  }
  progress_ = segment;
  const Eigen::Vector2d closest =
      segment < last ? Eigen::Vector2d(path_[segment] + fraction * (path_[segment + 1] - path_[segment]))
                     : path_[last];
  const double along =
      segment < last ? arc_[segment] + fraction * (arc_[segment + 1] - arc_[segment]) : arc_[last];
  const double left = arc_[last] - along;  // path length still to go [m]

  const double to_goal = (path_[last] - p).norm();
  if (to_goal <= config_.goal_tolerance && left <= config_.goal_tolerance + config_.lookahead) {
    reached_ = true;
    return {};
  }

  // The lookahead point: one lookahead along the path from the closest point, or the goal.
  Eigen::Vector2d target = path_[last];
  double need = config_.lookahead;
  Eigen::Vector2d from = closest;
  for (std::size_t s = segment; s < last; ++s) {
    const double d = (path_[s + 1] - from).norm();
    if (d >= need) {
      target = from + (path_[s + 1] - from) * (need / d);
      break;
    }
    need -= d;
    from = path_[s + 1];
  }

  // The target in the robot's frame.
  const Eigen::Vector2d d_W = target - p;
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  const double x_R = c * d_W.x() + s * d_W.y();
  const double y_R = -s * d_W.x() + c * d_W.y();
  const double distance2 = x_R * x_R + y_R * y_R;
  if (distance2 < kTiny * kTiny) return {};  // on the target already: nothing to steer by
  const double heading_error = std::atan2(y_R, x_R);
  if (std::abs(heading_error) > config_.rotate_in_place) {
    return {0.0, std::copysign(config_.max_turn_rate, heading_error)};
  }

  // Pure pursuit: the arc through the target, tangent to the heading, has curvature 2 y / d^2.
  const double curvature = 2.0 * y_R / distance2;
  const double slowdown =
      1.0 - (1.0 - config_.min_speed_fraction) * std::abs(heading_error) / config_.rotate_in_place;
  double v = config_.max_speed * slowdown;
  v = std::min(v, std::sqrt(2.0 * config_.approach_decel * std::max(left, to_goal)));
  double omega = v * curvature;
  if (std::abs(omega) > config_.max_turn_rate) {
    // Keep the arc, slower.
    omega = std::copysign(config_.max_turn_rate, omega);
    v = config_.max_turn_rate / std::abs(curvature);
  }
  return {v, omega};
}

std::span<const Eigen::Vector2d> PathFollower::remaining() const {
  if (reached_ || path_.empty()) return {};
  return std::span<const Eigen::Vector2d>(path_).subspan(progress_);
}

}  // namespace groundhog::planning
