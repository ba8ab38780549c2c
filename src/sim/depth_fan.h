#pragma once

// The depth sensor's fan of rays cast against the world's fixtures; private to the sim module. The world
// only hands it the bodies to cast against: the fan is geometry of its own, and the hottest part of a step
// (docs/benchmarks.md).

#include <cstdint>
#include <span>
#include <vector>

#include <box2d/box2d.h>

#include <groundhog/core/pose2.h>
#include <groundhog/sim/depth_scan.h>
#include <groundhog/sim/robot_config.h>

#include "map_rects.h"

namespace groundhog::sim::detail {

// The rays of one depth scan as Box2D segments from one origin.
struct FanRays {
  b2Vec2 origin{0.0f, 0.0f};
  std::vector<b2Vec2> ends;
  // The rest is made once with the fan.
  bool wedge = false;  // narrower than half a turn: nothing wholly outside the edge rays can be hit
  // From the fan's exact angles: bins of equal width in pseudo-angle from the middle ray (n / 2), from the
  // first ray's to the last's, with the rays below each bin's start counted and every ray below the last
  // bin's end (one bin holding every ray where they all lie along one line).
  float first_angle = 0.0f;              // the first ray's pseudo-angle, where bin 0 starts
  std::vector<std::uint32_t> bin_first;  // one more entry than bins
  float bin_scale = 0.0f;                // bins per unit of pseudo-angle
};

// A ray's direction prepared for slab tests: the inverse of each component, or 0 along an axis the ray does
// not move along.
struct RaySlab {
  float inverse[2];
};

// Casts a fan of rays without walking Box2D's tree once a ray (the walk dominated the step). The static
// fixtures near the fan come from the world's few walls and obstacles and the map's rectangles from their
// compact store (MapRects), each for a box around the fan and kept while later fans stay inside that box
// (static fixtures never move): Box2D's tree, which holds every map rectangle's fixture, is not walked. The
// boxes and people are few and are taken from their bodies. The fixtures whose boxes meet the fan's box,
// reach between its edge rays and lie within the longest ray's reach are taken band by band of how near they
// come to the origin; in a fan narrower than half a turn, each is tried on the rays its box's angular extent
// from the origin reaches (widened by what rounding can turn a ray or a corner) whose hit so far lies beyond
// it, and none is looked at once every ray's hit lies nearer than it. Every hit is the same
// b2Fixture::RayCast of the same segment that b2World::RayCast makes (for a map rectangle, ray_cast_rect: the
// same float operations on the same shape) and the closest is their minimum, which the order of trying them
// does not change, so the fractions equal b2World::RayCast's bit for bit with every map rectangle a fixture
// (DepthFan::scan_reference).
class FanCaster {
 public:
  // The closest fraction of each ray (1: no hit); `statics` are the static fixtures but the map's, `movable`
  // the bodies other than the static one and the robot's. With `closest_static`, the same over the static
  // fixtures alone, in the same pass. With `map`, the map's rectangles are cast from it (ray_cast_rect, the
  // same float operations as their fixtures') and their fixtures, all or some
  // (WorldConfig::lazy_map_fixtures), left out.
  void cast(std::span<const b2Fixture* const> statics, const MapRects* map,
            std::span<const b2Body* const> movable, const FanRays& rays, std::vector<float>& closest,
            std::vector<float>* closest_static = nullptr);

 private:
  struct Candidate {
    const b2Fixture* fixture;  // null for a map rectangle
    std::int32_t rect;         // the map rectangle's index, or -1
    b2AABB box;                // the fixture's own, not the tree's fattened one [m]
    float distance;            // from the origin to the box [m]
    bool movable;
  };
  // The rays [first, end) candidate c's box can reach, rounding included.
  void rays_of(const FanRays& rays, const Candidate& c, std::size_t& first, std::size_t& end) const;

  // Bands of distance over the rays' length: fine enough that their order is nearly nearest first without a
  // sort within them.
  static constexpr std::size_t kBands = 32;

  std::vector<Candidate> candidates_;
  std::vector<std::uint32_t> band_begin_;  // per band of distance, into in_bands_; one more entry than bands
  std::vector<std::uint32_t> in_bands_;    // the candidates band after band
  b2Vec2 axis_{1.0f, 0.0f};                // the fan's middle ray, for angles
  std::vector<float> ray_length_;          // [m]
  std::vector<RaySlab> ray_slab_;
  std::vector<std::uint64_t> open_;  // bit i: ray i may still meet the candidates to come
  std::vector<float> stop_;          // per ray, how far it reaches [m] with a slack, padded to fours
  float corner_error_ = 0.0f;        // [m] how far rounding can move a box's corner across its direction
  float ray_error_ = 0.0f;           // [rad] how far it can turn a ray
  bool cached_ = false;
  b2AABB cache_box_{};
  // The static fixtures whose own boxes meet cache_box_, with the boxes beside them (they never move): read
  // every scan, so kept in one array.
  struct StaticFixture {
    b2AABB box;
    const b2Fixture* fixture;  // null for a map rectangle
    std::int32_t rect;         // the map rectangle's index, or -1
  };
  std::vector<StaticFixture> static_;
  // Their boxes' bounds [m], in groups of four.
  std::vector<float> static_x0_, static_y0_, static_x1_, static_y1_;
  std::vector<std::uint32_t> map_ids_;  // scratch of the map's query
};

// The depth scans of one robot, with their scratch kept to spare allocations.
class DepthFan {
 public:
  explicit DepthFan(const DepthConfig& depth);
  // The world's map rectangles, outliving the fan: the scans cast the map from them.
  void use_map(const MapRects* map) { map_ = map; }
  // The world's static fixtures but the map's, outliving the fan (a few walls and obstacles: the fan's cache
  // is filled from them rather than by walking Box2D's tree, which holds the map's too).
  void use_statics(const std::vector<const b2Fixture*>* statics) { statics_ = statics; }

  // The scan from the robot's `pose` at `time` through FanCaster; `movable` are the bodies other than the
  // static one and the robot's. With `mapped`, the same rays on the static world alone, in the same pass.
  void scan(std::span<const b2Body* const> movable, const Pose2& pose, double time, DepthScan& out,
            DepthScan* mapped = nullptr);
  // The same fan cast ray by ray through b2World::RayCast: the reference scan must equal bit for bit.
  void scan_reference(const b2World& world, const Pose2& pose, double time, DepthScan& out);

 private:
  const FanRays& fan_rays(const Pose2& pose, double time, DepthScan& out);
  void fan_ranges(const std::vector<float>& closest, DepthScan& out) const;

  DepthConfig depth_;
  const MapRects* map_ = nullptr;
  const std::vector<const b2Fixture*>* statics_ = nullptr;
  FanRays rays_;
  std::vector<double> angles_;               // [rad] each ray's from the sensor's axis
  std::vector<Eigen::Vector2d> directions_;  // each ray's unit direction in the sensor's frame
  FanCaster caster_;
  std::vector<float> closest_;
  std::vector<float> closest_static_;
};

}  // namespace groundhog::sim::detail
