// A prototype of a cheaper depth fan, for measuring what changing World::scan_depth would save; the
// simulator does not use it. World::scan_depth walks Box2D's tree once per ray (31 walks a scan); this asks
// the tree once for the fixtures near the fan, keeps those whose boxes reach into the fan's wedge, sorts them
// by how near their boxes come to the sensor, and
// tests each ray against them nearest first, only where the ray crosses the box, until the next box lies
// beyond the hit found.
// Each hit comes from the same b2Fixture::RayCast on the same segment, so the ranges are the same, bit for
// bit (sim_bench checks it on every scan of its drives).
#pragma once

#include <vector>

#include <groundhog/core/pose2.h>
#include <groundhog/sim/robot_config.h>
#include <groundhog/sim/world.h>

class b2World;
class b2Body;
class b2Fixture;

namespace groundhog::bench {

class BatchedDepthFan {
 public:
  /// Casts the fan from `pose` (the robot's, as World::robot_pose gives it) in `world`, ignoring the robot's
  /// own body, as World::scan_depth does.
  void scan(const b2World& world, const b2Body* robot, const Pose2& pose, const sim::DepthConfig& depth,
            sim::DepthScan& out);

 private:
  struct Candidate {
    const b2Fixture* fixture;
    float lower_x, lower_y, upper_x, upper_y;  // its box [m]
    float distance;                            // from the sensor to the box [m]
  };
  std::vector<Candidate> candidates_;
};

}  // namespace groundhog::bench
