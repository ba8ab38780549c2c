#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace groundhog::sim {

/// A person of a crowd at one moment.
struct PersonState {
  std::uint64_t id = 0;  ///< unique within its crowd, stable while the person is present
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  ///< position [m]
  Eigen::Vector2d v_W = Eigen::Vector2d::Zero();  ///< velocity [m/s]
  double radius = 0.25;                           ///< [m]
};

}  // namespace groundhog::sim
