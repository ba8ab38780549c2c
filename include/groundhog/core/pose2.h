#pragma once

#include <Eigen/Core>

namespace groundhog {

/// A pose in the plane: where a body is and which way it faces, in the world frame W.
struct Pose2 {
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  ///< position [m]
  double theta = 0.0;                             ///< heading [rad], 0 along +x, positive counter-clockwise

  Pose2() = default;
  Pose2(double x, double y, double heading) : p_W(x, y), theta(heading) {}

  double x() const { return p_W.x(); }
  double y() const { return p_W.y(); }
};

/// Wraps an angle [rad] into (-pi, pi].
double wrap_angle(double angle);

/// Degrees to radians and back; headings are in degrees only at the YAML and CSV edges.
constexpr double kPi = 3.14159265358979323846;
constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

}  // namespace groundhog
