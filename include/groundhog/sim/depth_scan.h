#pragma once

#include <vector>

namespace groundhog::sim {

/// One depth scan: ranges [m] from the sensor along rays spread evenly over the field of view, from the
/// right edge (-fov/2) to the left edge (+fov/2). +inf means nothing within max_range; NaN means something
/// nearer than min_range, which the Kinect cannot measure.
struct DepthScan {
  double time = 0.0;          ///< [s] since midnight of day 0
  std::vector<double> angle;  ///< [rad] of each ray from the heading
  std::vector<double> range;  ///< [m]
};

}  // namespace groundhog::sim
