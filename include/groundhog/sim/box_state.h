#pragma once

#include <Eigen/Core>

#include <groundhog/core/pose2.h>

namespace groundhog::sim {

/// A calendar box present at one moment.
struct BoxState {
  int index;  ///< into WorldConfig::boxes
  Pose2 pose;
  Eigen::Vector2d size;
};

}  // namespace groundhog::sim
