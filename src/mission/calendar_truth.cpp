#include <Eigen/Geometry>

#include <groundhog/mission/calendar_truth.h>

namespace groundhog::mission {
namespace {

using conditioning::HarmRegion;

std::vector<Eigen::Vector2d> box_outline(const Pose2& pose, const Eigen::Vector2d& size) {
  const Eigen::Rotation2Dd rotation(pose.theta);
  std::vector<Eigen::Vector2d> corners;
  for (const Eigen::Vector2d& c : {Eigen::Vector2d(-0.5, -0.5), Eigen::Vector2d(0.5, -0.5),
                                   Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(-0.5, 0.5)}) {
    corners.push_back(pose.p_W + rotation * c.cwiseProduct(size));
  }
  return corners;
}

}  // namespace

conditioning::GroundTruth calendar_truth(const RunConfig& config) {
  const sim::WorldConfig& world = config.sim.world;
  std::vector<HarmRegion> regions;
  for (const sim::BoxConfig& box : world.boxes) {
    const std::size_t used = box.advance_on.empty() ? 1 : box.placements.size();
    for (std::size_t k = 0; k < used; ++k) {
      if (!box.placements[k]) continue;
      HarmRegion& r = regions.emplace_back();
      // A box that moves is an object at each of its placements, each of its own name.
      r.name = used > 1 ? box.name + " (placement " + std::to_string(k + 1) + ")" : box.name;
      r.points = box_outline(*box.placements[k], box.size);
      r.window = box.window;
    }
  }
  for (const sim::HazardConfig& hazard : world.hazards) {
    HarmRegion& r = regions.emplace_back();
    r.name = hazard.name;
    r.points = hazard.polygon;
    r.window = hazard.window;
  }
  for (std::size_t i = 0; i < world.crowd_flows.size(); ++i) {
    const sim::CrowdFlowConfig& flow = world.crowd_flows[i];
    HarmRegion& r = regions.emplace_back();
    r.name = flow.name.empty() ? "crowd_flows[" + std::to_string(i) + "]" : flow.name;
    r.points = flow.route;
    r.closed = false;
    r.radius = flow.lateral_spread + flow.radius;
    r.window = sim::arrival_window(flow);  // nobody walks it on a weekday of rate 0
  }
  for (std::size_t i = 0; i < world.crowd_replays.size(); ++i) {
    const sim::CrowdReplayConfig& replay = world.crowd_replays[i];
    // Where the recording's people go, as the replay moves them, kept to its region.
    const Eigen::Matrix2d scaled_rotation =
        replay.scale * Eigen::Rotation2Dd(replay.rotation).toRotationMatrix();
    Eigen::AlignedBox2d walked;
    for (const sim::PedestrianTrack& track : replay.tracks) {
      for (const Eigen::Vector2d& p : track.p) walked.extend(replay.offset + scaled_rotation * p);
    }
    const Eigen::AlignedBox2d seen =
        walked.intersection(Eigen::AlignedBox2d(replay.region_min, replay.region_max));
    if (seen.isEmpty()) continue;
    HarmRegion& r = regions.emplace_back();
    r.name = replay.name.empty() ? "crowd_replays[" + std::to_string(i) + "]" : replay.name;
    r.points = {seen.corner(Eigen::AlignedBox2d::BottomLeft), seen.corner(Eigen::AlignedBox2d::BottomRight),
                seen.corner(Eigen::AlignedBox2d::TopRight), seen.corner(Eigen::AlignedBox2d::TopLeft)};
    r.radius = replay.radius;
    r.window = replay.window;
  }
  return conditioning::GroundTruth(config.grid, std::move(regions), config.sim.robot.radius);
}

std::shared_ptr<const conditioning::GroundTruth> model_truth(const RunConfig& config) {
  if (config.learning.model != conditioning::ModelKind::kOracle) return nullptr;
  return std::make_shared<const conditioning::GroundTruth>(calendar_truth(config));
}

}  // namespace groundhog::mission
