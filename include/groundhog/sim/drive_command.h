#pragma once

namespace groundhog::sim {

/// A velocity command for a differential-drive base: forward speed and turn rate.
struct DriveCommand {
  double v = 0.0;      ///< forward speed [m/s], negative backwards
  double omega = 0.0;  ///< turn rate [rad/s], positive counter-clockwise
};

}  // namespace groundhog::sim
