#pragma once

// The map's rectangles as Box2D fixtures of a static body: all of them, or only those near the robot
// (WorldConfig::lazy_map_fixtures). World and the benchmarks' bare Box2D anchor share it, so that both hold
// the same static fixtures in every step.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <groundhog/sim/world_config.h>

class b2Body;
class b2Fixture;

namespace groundhog::sim {
namespace detail {
class MapRects;
}

class MapFixtures {
 public:
  /// A lazy store makes fixtures of the rectangles within kCreate [m] (on each axis) of a centre, the
  /// robot's position when it last moved more than kRecentre [m] from the centre, and destroys those
  /// beyond kKeep: every rectangle within kCreate - kRecentre = 1 m of the robot always has one, where
  /// Box2D's contacts form only within about 0.1 m of its disc.
  static constexpr double kCreate = 1.5;    ///< [m]
  static constexpr double kRecentre = 0.5;  ///< [m]
  static constexpr double kKeep = 2.5;      ///< [m]

  /// The map of `world` (none: no rectangles) merged into rectangles as World makes them solid, on
  /// `ground`, a static body at the origin; fixtures of all of them now, in the map's order, unless
  /// world.lazy_map_fixtures, then of those near `robot` [m].
  MapFixtures(const WorldConfig& world, b2Body* ground, const Eigen::Vector2d& robot);
  ~MapFixtures();
  MapFixtures(const MapFixtures&) = delete;
  MapFixtures& operator=(const MapFixtures&) = delete;

  /// With lazy fixtures, keeps those near the robot at `robot` [m]; whether any fixture was created or
  /// destroyed (then Box2D must pair before its next solve: the step must be Box2D's).
  bool follow(const Eigen::Vector2d& robot);

  /// The rectangles' bounding box with Box2D's polygon skin, as their fixtures' boxes give it [m].
  const Eigen::AlignedBox2d& bounds() const { return bounds_; }
  std::size_t rect_count() const;
  /// How many of them have a fixture now.
  int fixture_count() const;
  /// Whether rectangle k has a fixture now.
  bool has_fixture(std::uint32_t k) const;
  const detail::MapRects& rects() const { return *rects_; }

 private:
  void create(std::uint32_t k);

  std::unique_ptr<detail::MapRects> rects_;
  b2Body* ground_;
  bool lazy_;
  Eigen::AlignedBox2d bounds_;
  int eager_count_ = 0;
  std::vector<b2Fixture*> fixture_;  // lazy: per rectangle, its fixture or null
  std::vector<std::uint32_t> live_;  // lazy: the rectangles with a fixture, in the order they were made
  std::vector<std::uint32_t> near_;  // scratch
  Eigen::Vector2d centre_ = Eigen::Vector2d::Zero();
  bool centred_ = false;
};

}  // namespace groundhog::sim
