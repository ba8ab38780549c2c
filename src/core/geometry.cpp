#include <algorithm>
#include <cmath>
#include <limits>

#include <groundhog/core/geometry.h>

namespace groundhog {

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double distance_to_polygon(const Eigen::Vector2d& p, std::span<const Eigen::Vector2d> polygon) {
  if (point_in_polygon(p, polygon)) return 0.0;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0, j = polygon.size() - 1; k < polygon.size(); j = k++)
    nearest = std::min(nearest, distance_to_segment(p, polygon[j], polygon[k]));
  return nearest;
}

bool point_in_polygon(const Eigen::Vector2d& p, std::span<const Eigen::Vector2d> polygon) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

namespace {

// The sign of the turn a-b-c: > 0 counter-clockwise.
double turn(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d ab = b - a;
  const Eigen::Vector2d ac = c - a;
  return ab.x() * ac.y() - ab.y() * ac.x();
}

// Whether segments p-q and r-s cross or touch.
bool segments_meet(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r,
                   const Eigen::Vector2d& s) {
  const double d1 = turn(r, s, p);
  const double d2 = turn(r, s, q);
  const double d3 = turn(p, q, r);
  const double d4 = turn(p, q, s);
  if (((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) &&
      ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0)))
    return true;
  // Collinear touching: an end on the other segment.
  return (d1 == 0.0 && distance_to_segment(p, r, s) == 0.0) ||
         (d2 == 0.0 && distance_to_segment(q, r, s) == 0.0) ||
         (d3 == 0.0 && distance_to_segment(r, p, q) == 0.0) ||
         (d4 == 0.0 && distance_to_segment(s, p, q) == 0.0);
}

}  // namespace

double distance_segment_to_box(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                               const Eigen::AlignedBox2d& box) {
  if (box.contains(a) || box.contains(b)) return 0.0;
  const Eigen::Vector2d corners[4] = {
      box.corner(Eigen::AlignedBox2d::BottomLeft), box.corner(Eigen::AlignedBox2d::BottomRight),
      box.corner(Eigen::AlignedBox2d::TopRight), box.corner(Eigen::AlignedBox2d::TopLeft)};
  double nearest = (a - a.cwiseMax(box.min()).cwiseMin(box.max())).norm();
  nearest = std::min(nearest, (b - b.cwiseMax(box.min()).cwiseMin(box.max())).norm());
  for (int k = 0; k < 4; ++k) {
    if (segments_meet(a, b, corners[k], corners[(k + 1) % 4])) return 0.0;
    nearest = std::min(nearest, distance_to_segment(corners[k], a, b));
  }
  return nearest;
}

}  // namespace groundhog
