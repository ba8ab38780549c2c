#include "depth_prototype.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <box2d/box2d.h>

namespace groundhog::bench {
namespace {

b2Vec2 to_b2(const Eigen::Vector2d& p) { return {static_cast<float>(p.x()), static_cast<float>(p.y())}; }

// Whether the segment p + u (q - p), u in [0, u_max], meets the box (slab test, with a little slack so that
// rounding never hides a hit the exact test would find).
bool crosses(const b2Vec2& p, const b2Vec2& q, float u_max, float lx, float ly, float ux, float uy) {
  constexpr float kSlack = 1e-4f;  // [m]
  float lo = 0.0f;
  float hi = u_max;
  const float d[2] = {q.x - p.x, q.y - p.y};
  const float o[2] = {p.x, p.y};
  const float l[2] = {lx - kSlack, ly - kSlack};
  const float u[2] = {ux + kSlack, uy + kSlack};
  for (int axis = 0; axis < 2; ++axis) {
    if (std::abs(d[axis]) < 1e-12f) {
      if (o[axis] < l[axis] || o[axis] > u[axis]) return false;
      continue;
    }
    float t0 = (l[axis] - o[axis]) / d[axis];
    float t1 = (u[axis] - o[axis]) / d[axis];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (lo > hi) return false;
  }
  return true;
}

class Collect : public b2QueryCallback {
 public:
  Collect(const b2Body* robot, std::vector<const b2Fixture*>& out) : robot_(robot), out_(out) {}
  bool ReportFixture(b2Fixture* fixture) override {
    if (fixture->GetBody() != robot_) out_.push_back(fixture);
    return true;
  }

 private:
  const b2Body* robot_;
  std::vector<const b2Fixture*>& out_;
};

}  // namespace

void BatchedDepthFan::scan(const b2World& world, const b2Body* robot, const Pose2& pose,
                           const sim::DepthConfig& depth, sim::DepthScan& out) {
  // The rays exactly as World::scan_depth builds them.
  const Eigen::Rotation2Dd rotation(pose.theta);
  const Eigen::Vector2d origin = pose.p_W + rotation * depth.mount;
  out.angle.resize(static_cast<std::size_t>(depth.rays));
  out.range.resize(static_cast<std::size_t>(depth.rays));
  const b2Vec2 p = to_b2(origin);
  b2AABB box;
  box.lowerBound = box.upperBound = p;
  std::vector<b2Vec2> ends(static_cast<std::size_t>(depth.rays));
  for (int i = 0; i < depth.rays; ++i) {
    const double angle =
        depth.rays == 1 ? 0.0 : -0.5 * depth.field_of_view + depth.field_of_view * i / (depth.rays - 1);
    out.angle[static_cast<std::size_t>(i)] = angle;
    const Eigen::Vector2d end = origin + depth.max_range * Eigen::Vector2d(std::cos(pose.theta + angle),
                                                                           std::sin(pose.theta + angle));
    const b2Vec2 q = to_b2(end);
    ends[static_cast<std::size_t>(i)] = q;
    box.lowerBound = b2Min(box.lowerBound, q);
    box.upperBound = b2Max(box.upperBound, q);
  }
  // One walk of the tree for the whole fan.
  std::vector<const b2Fixture*> found;
  Collect collect(robot, found);
  world.QueryAABB(&collect, box);
  // Boxes wholly outside the wedge between the first and the last ray cannot be hit (the fan is narrower
  // than half a turn).
  const b2Vec2 right = ends.front() - p;
  const b2Vec2 left = ends.back() - p;
  const auto outside = [&](const b2AABB& a) {
    const b2Vec2 corners[4] = {
        a.lowerBound, {a.upperBound.x, a.lowerBound.y}, a.upperBound, {a.lowerBound.x, a.upperBound.y}};
    bool beyond_right = true;
    bool beyond_left = true;
    for (const b2Vec2& corner : corners) {
      const b2Vec2 v = corner - p;
      beyond_right = beyond_right && b2Cross(right, v) < -1e-4f;
      beyond_left = beyond_left && b2Cross(left, v) > 1e-4f;
    }
    return beyond_right || beyond_left;
  };
  candidates_.clear();
  for (const b2Fixture* f : found) {
    const b2AABB& a = f->GetAABB(0);
    if (outside(a)) continue;
    const float dx = std::max({a.lowerBound.x - p.x, 0.0f, p.x - a.upperBound.x});
    const float dy = std::max({a.lowerBound.y - p.y, 0.0f, p.y - a.upperBound.y});
    candidates_.push_back(
        {f, a.lowerBound.x, a.lowerBound.y, a.upperBound.x, a.upperBound.y, std::sqrt(dx * dx + dy * dy)});
  }
  std::sort(candidates_.begin(), candidates_.end(),
            [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
  constexpr float kSlack = 1e-3f;  // [m]: a box this much beyond the hit is still tried
  for (int i = 0; i < depth.rays; ++i) {
    const b2Vec2& q = ends[static_cast<std::size_t>(i)];
    const float length = (q - p).Length();
    float closest = 1.0f;
    for (const Candidate& c : candidates_) {
      if (c.distance > closest * length + kSlack) break;  // every later box lies beyond the hit
      if (!crosses(p, q, closest, c.lower_x, c.lower_y, c.upper_x, c.upper_y)) continue;
      b2RayCastInput input;
      input.p1 = p;
      input.p2 = q;
      input.maxFraction = closest;
      b2RayCastOutput hit;
      if (c.fixture->RayCast(&hit, input, 0) && hit.fraction < closest) closest = hit.fraction;
    }
    double range = std::numeric_limits<double>::infinity();
    if (closest < 1.0f) {
      range = closest * depth.max_range;
      if (range < depth.min_range) range = std::numeric_limits<double>::quiet_NaN();
    }
    out.range[static_cast<std::size_t>(i)] = range;
  }
}

}  // namespace groundhog::bench
