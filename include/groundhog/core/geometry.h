#pragma once

#include <span>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace groundhog {

/// Whether a point lies inside a simple polygon (even-odd rule).
bool point_in_polygon(const Eigen::Vector2d& p, std::span<const Eigen::Vector2d> polygon);
/// From p to the segment a-b [m] (to a when the segment has no length).
double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b);
/// From p to a simple polygon's area [m]: 0 inside it.
double distance_to_polygon(const Eigen::Vector2d& p, std::span<const Eigen::Vector2d> polygon);
/// From the segment a-b to a rectangle's area [m]: 0 when they meet.
double distance_segment_to_box(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                               const Eigen::AlignedBox2d& box);

}  // namespace groundhog
