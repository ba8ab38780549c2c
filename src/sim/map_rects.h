#pragma once

// The map's rectangles in one compact array with a grid of buckets over them; private to the sim module. The
// depth fan casts against them directly and the world makes Box2D fixtures of those near the robot
// (MapFixtures), so that neither needs a fixture of every rectangle.

#include <cstdint>
#include <span>
#include <vector>

#include <box2d/box2d.h>

#include <groundhog/sim/static_geometry.h>

namespace groundhog::sim::detail {

// A rectangle as b2PolygonShape::SetAsBox is given it, in Box2D's floats [m]: centre and half extents.
struct MapRect {
  float cx = 0.0f;
  float cy = 0.0f;
  float hx = 0.0f;
  float hy = 0.0f;
};

// The segment p + u (q - p)'s fraction u where it enters the rectangle, by the same float operations as
// b2PolygonShape::RayCast on the rectangle's fixture (the static body's transform is the identity); false if
// it does not enter it below max_fraction.
bool ray_cast_rect(const MapRect& rect, const b2Vec2& p, const b2Vec2& q, float max_fraction,
                   float& fraction);

class MapRects {
 public:
  MapRects() = default;
  // `cell` [m] is the map's resolution: the buckets are some cells wide.
  MapRects(const std::vector<Rect>& rects, double cell);

  bool empty() const { return rects_.empty(); }
  std::span<const MapRect> rects() const { return rects_; }
  // The shape Box2D's fixture of rectangle k holds.
  b2PolygonShape shape(std::uint32_t k) const;

  // Appends to `out` every rectangle whose box, grown by `grow` [m], meets the box lo..hi [m], each once.
  void query(const b2Vec2& lo, const b2Vec2& hi, float grow, std::vector<std::uint32_t>& out) const;

 private:
  static constexpr double kMargin = 0.01;  // [m] a rectangle is listed in the buckets this near it, too

  void next_epoch() const;

  std::vector<MapRect> rects_;
  double origin_x_ = 0.0;  // [m] lower-left corner of bucket (0, 0)
  double origin_y_ = 0.0;  // [m]
  double side_ = 1.0;      // [m] of a square bucket
  int nx_ = 0;
  int ny_ = 0;
  std::vector<std::uint32_t> begin_;  // per bucket, row-major, into ids_; one more entry than buckets
  std::vector<std::uint32_t> ids_;
  // Per rectangle, the last query that met it: each is reported once.
  mutable std::vector<std::uint32_t> stamp_;
  mutable std::uint32_t epoch_ = 0;
};

}  // namespace groundhog::sim::detail
