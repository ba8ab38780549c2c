#include "depth_fan.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <Eigen/Geometry>

#include "box2d_glue.h"

namespace groundhog::sim::detail {
namespace {

// The closest hit of a ray that is not the robot itself.
class ClosestHit : public b2RayCastCallback {
 public:
  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float fraction) override {
    if (kind_of(fixture) == FixtureKind::kRobot) return -1.0f;  // ignore, continue
    closest = fraction;
    return fraction;  // clip the ray to this hit
  }
  float closest = 1.0f;
};

// [m] a segment this near a box may still hit it: Box2D's ray cast rounds too. Far from the origin, where
// a float's step is coarser, the caster widens it to a few steps.
constexpr float kHitSlack = 1e-4f;
// [m^2] of cross product by which a box may seem beyond an edge ray and still be tried, against rounding.
constexpr float kCrossSlack = 1e-4f;

// Whether the segment p + u (q - p), u in [0, u_max], meets the box, with a slack so that rounding (here and
// in multiplying by the inverse direction) never drops a box the fixture's own ray cast would hit.
bool segment_meets(const b2Vec2& p, const RaySlab& slab, float u_max, const b2AABB& box, float slack) {
  float lo = 0.0f;
  float hi = u_max;
  const float o[2] = {p.x, p.y};
  const float l[2] = {box.lowerBound.x - slack, box.lowerBound.y - slack};
  const float u[2] = {box.upperBound.x + slack, box.upperBound.y + slack};
  for (int axis = 0; axis < 2; ++axis) {
    if (slab.inverse[axis] == 0.0f) {  // the ray does not move along this axis
      if (o[axis] < l[axis] || o[axis] > u[axis]) return false;
      continue;
    }
    float t0 = (l[axis] - o[axis]) * slab.inverse[axis];
    float t1 = (u[axis] - o[axis]) * slab.inverse[axis];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (lo > hi) return false;
  }
  return true;
}

// Whether `inner` lies wholly in `outer`.
bool contains(const b2AABB& outer, const b2AABB& inner) {
  return outer.lowerBound.x <= inner.lowerBound.x && outer.lowerBound.y <= inner.lowerBound.y &&
         inner.upperBound.x <= outer.upperBound.x && inner.upperBound.y <= outer.upperBound.y;
}

// Whether the box lies wholly beyond the rightmost ray (`right`, from the origin p) or wholly beyond the
// leftmost (`left`). Inline:
// it is asked of every fixture near the fan, every scan.
// The cross product of an edge ray with a box's corners is linear in the corner, so its largest and smallest
// are at the corners the ray's direction picks: one corner a test, not four.
inline bool outside_wedge(const b2Vec2& p, const b2Vec2& right, const b2Vec2& left, const b2AABB& box) {
  const float lx = box.lowerBound.x - p.x;
  const float ly = box.lowerBound.y - p.y;
  const float ux = box.upperBound.x - p.x;
  const float uy = box.upperBound.y - p.y;
  // Wholly right of the rightmost ray: even the corner most to its left is right of it.
  const b2Vec2 most_left(right.y > 0.0f ? lx : ux, right.x > 0.0f ? uy : ly);
  if (b2Cross(right, most_left) < -kCrossSlack) return true;
  const b2Vec2 most_right(left.y > 0.0f ? ux : lx, left.x > 0.0f ? ly : uy);
  return b2Cross(left, most_right) > kCrossSlack;
}

// A monotonic stand-in for the angle of (x, y) in (-pi, pi], in (-2, 2]: cheaper than atan2, and all that
// ordering needs.
inline float pseudo_angle(float x, float y) {
  const float r = std::abs(x) + std::abs(y);
  if (r == 0.0f) return 0.0f;
  return y >= 0.0f ? 1.0f - x / r : x / r - 1.0f;
}

}  // namespace

void FanCaster::rays_of(const FanRays& rays, const Candidate& c, std::size_t& first, std::size_t& end) const {
  first = 0;
  end = rays.ends.size();
  constexpr float kNear = 0.05f;  // [m]: a box nearer than this is given to every ray, against rounding
  if (c.distance < kNear) return;
  const b2Vec2& p = rays.origin;
  const b2AABB& box = c.box;
  // The box's angular extent from the origin, which lies outside it, is that of its two corners on the
  // outline seen from there: on one side of the box, those of that side; beyond a corner, the two beside it.
  const float lx = box.lowerBound.x - p.x;
  const float ly = box.lowerBound.y - p.y;
  const float ux = box.upperBound.x - p.x;
  const float uy = box.upperBound.y - p.y;
  const int sx = ux < 0.0f ? 1 : (lx > 0.0f ? -1 : 0);  // the origin's side of the box along x
  const int sy = uy < 0.0f ? 1 : (ly > 0.0f ? -1 : 0);
  if (sx == 0 && sy == 0) return;  // not outside the box after all
  b2Vec2 corners[2];
  if (sx == 0) {
    const float y = sy < 0 ? ly : uy;
    corners[0].Set(lx, y);
    corners[1].Set(ux, y);
  } else if (sy == 0) {
    const float x = sx < 0 ? lx : ux;
    corners[0].Set(x, ly);
    corners[1].Set(x, uy);
  } else if (sx == sy) {
    corners[0].Set(ux, ly);
    corners[1].Set(lx, uy);
  } else {
    corners[0].Set(lx, ly);
    corners[1].Set(ux, uy);
  }
  float lo = 2.0f;
  float hi = -2.0f;
  bool left = false;
  bool right = false;
  bool behind = false;
  for (const b2Vec2& corner : corners) {
    const float x = b2Dot(axis_, corner);
    const float y = b2Cross(axis_, corner);
    left = left || y > 0.0f;
    right = right || y < 0.0f;
    behind = behind || x < 0.0f;
    const float a = pseudo_angle(x, y);
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
  // A box reaching behind the origin on both sides may span the cut: every ray tries it.
  if (left && right && behind) return;
  // The rays of the bins lo and hi fall in, widened by how far rounding can turn a ray or a corner (a
  // pseudo-angle turns no faster than the angle): the box's own slack and its corners' rounding seen from
  // this near, the rays' own, and the bins' arithmetic.
  const float widen = corner_error_ / c.distance + ray_error_;
  const std::size_t last_bin = rays.bin_first.size() - 2;
  const auto bin_of = [&](float a) {
    const float b = (a - rays.first_angle) * rays.bin_scale;
    // Clamped before the conversion, which a value beyond size_t's range would make undefined.
    if (!(b > 0.0f)) return std::size_t{0};
    return b >= static_cast<float>(last_bin) ? last_bin : static_cast<std::size_t>(b);
  };
  first = rays.bin_first[bin_of(lo - widen)];
  end = rays.bin_first[bin_of(hi + widen) + 1];
}

void FanCaster::cast(std::span<const b2Fixture* const> statics, const MapRects* map,
                     std::span<const b2Body* const> movable, const FanRays& rays, std::vector<float>& closest,
                     std::vector<float>* closest_static) {
  closest.assign(rays.ends.size(), 1.0f);
  if (closest_static != nullptr) closest_static->assign(rays.ends.size(), 1.0f);
  if (rays.ends.empty()) return;
  b2AABB fan_box;
  fan_box.lowerBound = fan_box.upperBound = rays.origin;
  for (const b2Vec2& end : rays.ends) {
    fan_box.lowerBound = b2Min(fan_box.lowerBound, end);
    fan_box.upperBound = b2Max(fan_box.upperBound, end);
  }
  if (!cached_ || !contains(cache_box_, fan_box)) {
    constexpr float kCacheMargin = 2.0f;  // [m] around the fan: a fan moved less stays inside
    cache_box_.lowerBound = fan_box.lowerBound - b2Vec2(kCacheMargin, kCacheMargin);
    cache_box_.upperBound = fan_box.upperBound + b2Vec2(kCacheMargin, kCacheMargin);
    static_.clear();
    // The fixtures' own boxes: one that misses the cache's box misses every fan's within it.
    for (const b2Fixture* fixture : statics) {
      const b2AABB& box = fixture->GetAABB(0);
      if (b2TestOverlap(box, cache_box_)) static_.push_back({box, fixture, -1});
    }
    if (map != nullptr) {
      // The map's rectangles from the compact store, with the boxes Box2D would give their fixtures.
      map_ids_.clear();
      map->query(cache_box_.lowerBound, cache_box_.upperBound, 0.0f, map_ids_);
      const float r = b2_polygonRadius;
      for (const std::uint32_t k : map_ids_) {
        const MapRect& m = map->rects()[k];
        b2AABB box;
        box.lowerBound.Set(m.cx - m.hx - r, m.cy - m.hy - r);
        box.upperBound.Set(m.cx + m.hx + r, m.cy + m.hy + r);
        static_.push_back({box, nullptr, static_cast<std::int32_t>(k)});
      }
    }
    // Their bounds apart, four to a group (the last one filled with boxes beyond everything), so that a scan
    // tests four against the fan's box at once.
    const std::size_t groups = (static_.size() + 3) / 4;
    for (std::vector<float>* bound : {&static_x0_, &static_y0_, &static_x1_, &static_y1_})
      bound->assign(4 * groups, std::numeric_limits<float>::infinity());
    for (std::size_t k = 0; k < static_.size(); ++k) {
      static_x0_[k] = static_[k].box.lowerBound.x;
      static_y0_[k] = static_[k].box.lowerBound.y;
      static_x1_[k] = static_[k].box.upperBound.x;
      static_y1_[k] = static_[k].box.upperBound.y;
    }
    cached_ = true;
  }
  const b2Vec2& p = rays.origin;
  const std::size_t n = rays.ends.size();
  // Each ray's length and inverse direction.
  ray_length_.resize(n);
  ray_slab_.resize(n);
  const auto inverse_of = [](float d) { return std::abs(d) >= 1e-12f ? 1.0f / d : 0.0f; };
  for (std::size_t i = 0; i < n; ++i) {
    const b2Vec2 d = rays.ends[i] - p;
    ray_slab_[i].inverse[0] = inverse_of(d.x);
    ray_slab_[i].inverse[1] = inverse_of(d.y);
    ray_length_[i] = d.Length();
  }
  const float longest = *std::max_element(ray_length_.begin(), ray_length_.end());  // [m]
  constexpr float kSlack = 1e-3f;        // [m]: a box this little beyond the hit is still tried
  const float reach = longest + kSlack;  // [m] no ray reaches farther
  candidates_.clear();
  // A candidate if its box meets the fan's box (every ray lies in it), grown by what rounding can move a
  // ray's points (a few float epsilons of the coordinates, at least kHitSlack), reaches between the edge rays
  // and lies within the longest ray's reach. Read for every fixture near the fan, so held apart from what the
  // loop writes.
  const double coordinate = std::max(std::abs(p.x), std::abs(p.y)) + longest;     // [m]
  const double error = 8.0 * std::numeric_limits<float>::epsilon() * coordinate;  // [m]
  const float hit_slack = std::max(kHitSlack, static_cast<float>(error));         // [m]
  const float x0 = fan_box.lowerBound.x - hit_slack;
  const float y0 = fan_box.lowerBound.y - hit_slack;
  const float x1 = fan_box.upperBound.x + hit_slack;
  const float y1 = fan_box.upperBound.y + hit_slack;
  const bool wedge = rays.wedge;
  const b2Vec2 right = rays.ends.front() - p;
  const b2Vec2 left = rays.ends.back() - p;
  const auto meets_fan_box = [&](const b2AABB& box) {
    return !(box.lowerBound.x > x1 || box.lowerBound.y > y1 || box.upperBound.x < x0 ||
             box.upperBound.y < y0);
  };
  // The rest, of a box that meets the fan's box.
  const auto consider = [&, p](const b2Fixture* fixture, std::int32_t rect, const b2AABB& box,
                               bool is_movable) {
    if (wedge && outside_wedge(p, right, left, box)) return;
    const float dx = std::max({box.lowerBound.x - p.x, 0.0f, p.x - box.upperBound.x});
    const float dy = std::max({box.lowerBound.y - p.y, 0.0f, p.y - box.upperBound.y});
    const float distance = std::sqrt(dx * dx + dy * dy);
    if (distance > reach) return;  // beyond every ray's end
    candidates_.push_back({fixture, rect, box, distance, is_movable});
  };
  for (std::size_t k = 0; k < static_x0_.size(); k += 4) {
#if defined(__SSE2__)
    // consider's tests, four boxes at once, with the same float operations.
    const __m128 bx0 = _mm_loadu_ps(&static_x0_[k]);
    const __m128 by0 = _mm_loadu_ps(&static_y0_[k]);
    const __m128 bx1 = _mm_loadu_ps(&static_x1_[k]);
    const __m128 by1 = _mm_loadu_ps(&static_y1_[k]);
    __m128 out = _mm_or_ps(_mm_or_ps(_mm_cmpgt_ps(bx0, _mm_set1_ps(x1)), _mm_cmpgt_ps(by0, _mm_set1_ps(y1))),
                           _mm_or_ps(_mm_cmplt_ps(bx1, _mm_set1_ps(x0)), _mm_cmplt_ps(by1, _mm_set1_ps(y0))));
    if (_mm_movemask_ps(out) == 15) continue;
    const __m128 px = _mm_set1_ps(p.x);
    const __m128 py = _mm_set1_ps(p.y);
    const __m128 lx = _mm_sub_ps(bx0, px);
    const __m128 ly = _mm_sub_ps(by0, py);
    const __m128 ux = _mm_sub_ps(bx1, px);
    const __m128 uy = _mm_sub_ps(by1, py);
    if (wedge) {
      const __m128 right_cross = _mm_sub_ps(_mm_mul_ps(_mm_set1_ps(right.x), right.x > 0.0f ? uy : ly),
                                            _mm_mul_ps(_mm_set1_ps(right.y), right.y > 0.0f ? lx : ux));
      const __m128 left_cross = _mm_sub_ps(_mm_mul_ps(_mm_set1_ps(left.x), left.x > 0.0f ? ly : uy),
                                           _mm_mul_ps(_mm_set1_ps(left.y), left.y > 0.0f ? ux : lx));
      out = _mm_or_ps(out, _mm_or_ps(_mm_cmplt_ps(right_cross, _mm_set1_ps(-kCrossSlack)),
                                     _mm_cmpgt_ps(left_cross, _mm_set1_ps(kCrossSlack))));
    }
    const __m128 zero = _mm_setzero_ps();
    const __m128 dx = _mm_max_ps(_mm_max_ps(lx, zero), _mm_sub_ps(px, bx1));
    const __m128 dy = _mm_max_ps(_mm_max_ps(ly, zero), _mm_sub_ps(py, by1));
    const __m128 distance = _mm_sqrt_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)));
    out = _mm_or_ps(out, _mm_cmpgt_ps(distance, _mm_set1_ps(reach)));
    float distances[4];
    _mm_storeu_ps(distances, distance);
    for (unsigned in = ~static_cast<unsigned>(_mm_movemask_ps(out)) & 15u; in != 0; in &= in - 1) {
      const std::size_t j = static_cast<std::size_t>(std::countr_zero(in));
      const StaticFixture& s = static_[k + j];
      candidates_.push_back({s.fixture, s.rect, s.box, distances[j], false});
    }
#else
    for (std::size_t j = k; j < std::min(k + 4, static_.size()); ++j) {
      if (meets_fan_box(static_[j].box)) consider(static_[j].fixture, static_[j].rect, static_[j].box, false);
    }
#endif
  }
  for (const b2Body* body : movable) {
    for (const b2Fixture* f = body->GetFixtureList(); f != nullptr; f = f->GetNext()) {
      if (meets_fan_box(f->GetAABB(0))) consider(f, -1, f->GetAABB(0), true);
    }
  }
  if (rays.wedge) {
    // Angles in the frame of the fan's middle ray, so that the fan lies well away from the cut behind it.
    axis_ = rays.ends[n / 2] - p;
    axis_.Normalize();
    // The float rays' and axis's directions are off the fan's exact angles by the rounding of their ends and
    // origin, at most `error` over the rays' length; a corner's direction by that over its distance.
    corner_error_ = hit_slack + static_cast<float>(error);
    ray_error_ = longest > 0.0f ? static_cast<float>(error / longest) + 1e-6f : 4.0f;
  }
  // The candidates in bands of distance, counted into place: nearer bands first, and no sort within a band.
  const float band_width = (longest + kSlack) / static_cast<float>(kBands);
  const auto band_of = [&](float distance) {
    return std::min(static_cast<std::size_t>(distance / band_width), std::size_t{kBands - 1});
  };
  band_begin_.assign(kBands + 1, 0);
  for (const Candidate& c : candidates_) ++band_begin_[band_of(c.distance) + 1];
  for (std::size_t b = 0; b < kBands; ++b) band_begin_[b + 1] += band_begin_[b];
  in_bands_.resize(band_begin_[kBands]);
  for (std::uint32_t k = 0; k < candidates_.size(); ++k)
    in_bands_[band_begin_[band_of(candidates_[k].distance)]++] = k;
  // Filling moved each band's begin to the next band's: move them back.
  for (std::size_t b = kBands; b > 0; --b) band_begin_[b] = band_begin_[b - 1];
  band_begin_[0] = 0;
  const bool both = closest_static != nullptr;
  std::vector<float>& reach_of = both ? *closest_static : closest;  // the fractions a ray stops at
  // The rays that may still meet a box `distance` [m] from the origin or farther, as bits in `open_`; false
  // when there are none: then no later candidate can be hit, for they lie farther still (to within the
  // rounding of which band a distance falls in, far below the rays' slack).
  const std::size_t words = (n + 63) / 64;
  open_.resize(words);
  // Each ray's reach [m] with the slack, kept as its hit comes nearer; padded to whole groups of four with
  // rays that reach nowhere.
  const auto reach_now = [&](std::size_t i) { return reach_of[i] * ray_length_[i] + kSlack; };
  stop_.assign((n + 3) & ~std::size_t{3}, -std::numeric_limits<float>::infinity());
  for (std::size_t i = 0; i < n; ++i) stop_[i] = reach_now(i);
  const auto rays_open_at = [&](float distance) {
    std::fill(open_.begin(), open_.end(), std::uint64_t{0});
    std::uint64_t any = 0;
    for (std::size_t i = 0; i < n; i += 4) {
#if defined(__SSE2__)
      const auto bits = static_cast<std::uint64_t>(
          _mm_movemask_ps(_mm_cmpge_ps(_mm_loadu_ps(&stop_[i]), _mm_set1_ps(distance))));
#else
      std::uint64_t bits = 0;
      for (std::size_t k = 0; k < 4; ++k) bits |= static_cast<std::uint64_t>(stop_[i + k] >= distance) << k;
#endif
      open_[i >> 6] |= bits << (i & 63);
      any |= bits;
    }
    return any != 0;
  };
  // Tries candidate c on ray i. The nearest hit of all fixtures, and of the static ones alone: each hit's
  // fraction does not depend on the fraction it is tried against, which only refuses hits beyond it (to
  // within the rounding of Box2D's comparison, as b2World::RayCast's own clipping), so both are the minimum
  // of the same values a ray-by-ray cast finds, in whatever order they are tried.
  const auto try_ray = [&](const Candidate& c, std::size_t i) {
    float& nearest = closest[i];
    if (c.distance > stop_[i]) return;  // the ray stops before the box
    const float limit = c.movable || !both ? nearest : (*closest_static)[i];
    if (c.movable && c.distance > nearest * ray_length_[i] + kSlack) return;
    if (!segment_meets(p, ray_slab_[i], limit, c.box, hit_slack)) return;
    const b2Vec2& q = rays.ends[i];
    float fraction;
    if (c.rect >= 0) {
      if (!ray_cast_rect(map->rects()[static_cast<std::size_t>(c.rect)], p, q, limit, fraction)) return;
    } else {
      b2RayCastInput input;
      input.p1 = p;
      input.p2 = q;
      input.maxFraction = limit;
      b2RayCastOutput hit;
      if (!c.fixture->RayCast(&hit, input, 0)) return;
      fraction = hit.fraction;
    }
    if (fraction >= limit) return;
    nearest = std::min(nearest, fraction);
    if (both && !c.movable) (*closest_static)[i] = fraction;
    stop_[i] = reach_now(i);
  };
  // Tries candidate c on the rays its box reaches that are still open.
  const auto try_candidate = [&](const Candidate& c) {
    std::size_t first = 0;
    std::size_t end = n;
    if (rays.wedge) rays_of(rays, c, first, end);
    if (first >= end) return;
    const std::size_t last = end - 1;
    for (std::size_t w = first >> 6; w <= last >> 6; ++w) {
      std::uint64_t bits = open_[w];
      if (w == first >> 6) bits &= ~std::uint64_t{0} << (first & 63);
      if (w == last >> 6 && (last & 63) != 63) bits &= (std::uint64_t{1} << ((last & 63) + 1)) - 1;
      for (; bits != 0; bits &= bits - 1) {
        const std::size_t i = (w << 6) | static_cast<std::size_t>(std::countr_zero(bits));
        try_ray(c, i);
      }
    }
  };
  constexpr std::size_t kRefresh = 8;  // candidates between two looks at which rays are still open
  for (std::size_t b = 0; b < kBands; ++b) {
    const std::uint32_t begin = band_begin_[b];
    const std::uint32_t end = band_begin_[b + 1];
    const float band_start = static_cast<float>(b) * band_width;  // [m]
    for (std::uint32_t k = begin; k < end; ++k) {
      if ((k - begin) % kRefresh == 0 && !rays_open_at(band_start)) return;  // no ray reaches this band
      try_candidate(candidates_[in_bands_[k]]);
    }
  }
}

void DepthFan::scan(std::span<const b2Body* const> movable, const Pose2& pose, double time, DepthScan& out,
                    DepthScan* mapped) {
  caster_.cast(statics_ != nullptr ? std::span<const b2Fixture* const>(*statics_)
                                   : std::span<const b2Fixture* const>(),
               map_, movable, fan_rays(pose, time, out), closest_,
               mapped != nullptr ? &closest_static_ : nullptr);
  fan_ranges(closest_, out);
  if (mapped != nullptr) {
    mapped->time = out.time;
    mapped->angle = out.angle;
    mapped->range.resize(out.range.size());
    fan_ranges(closest_static_, *mapped);
  }
}

void DepthFan::scan_reference(const b2World& world, const Pose2& pose, double time, DepthScan& out) {
  const FanRays& fan = fan_rays(pose, time, out);
  closest_.resize(fan.ends.size());
  for (std::size_t i = 0; i < fan.ends.size(); ++i) {
    ClosestHit hit;
    world.RayCast(&hit, fan.origin, fan.ends[i]);
    closest_[i] = hit.closest;
  }
  fan_ranges(closest_, out);
}

// One sine and cosine a scan, not one a ray: each ray's direction in the sensor's frame, made here and turned
// by the heading at each scan. That differs from the cosine and sine of the summed angle by an ulp of a
// double or so, which the rays' float ends almost never keep.
DepthFan::DepthFan(const DepthConfig& depth) : depth_(depth) {
  for (int i = 0; i < depth_.rays; ++i) {
    const double angle =
        depth_.rays == 1 ? 0.0 : -0.5 * depth_.field_of_view + depth_.field_of_view * i / (depth_.rays - 1);
    angles_.push_back(angle);
    directions_.emplace_back(std::cos(angle), std::sin(angle));
  }
  // The rays' pseudo-angles from the middle ray, exact: a scan's float rays differ from them by their
  // rounding, which FanCaster::cast widens each box's rays by.
  rays_.wedge = depth_.field_of_view < kPi;
  const std::size_t n = angles_.size();
  if (n == 0) return;
  std::vector<float> angle;
  for (const double a : angles_) {
    const double from_middle = a - angles_[n / 2];
    angle.push_back(
        pseudo_angle(static_cast<float>(std::cos(from_middle)), static_cast<float>(std::sin(from_middle))));
  }
  rays_.first_angle = angle.front();
  const std::size_t bins = 8 * n;
  const float width = (angle.back() - angle.front()) / static_cast<float>(bins);
  if (!(width > 0.0f) || !std::isfinite(1.0f / width)) {
    // Rays all (or all but) along one line: one bin, every box given every ray.
    rays_.bin_first = {0, static_cast<std::uint32_t>(n)};
    rays_.bin_scale = 0.0f;
    return;
  }
  rays_.bin_scale = 1.0f / width;
  rays_.bin_first.resize(bins + 1);
  std::size_t below = 0;
  for (std::size_t b = 0; b < bins; ++b) {
    const float start = angle.front() + static_cast<float>(b) * width;
    while (below < n && angle[below] < start) ++below;
    rays_.bin_first[b] = static_cast<std::uint32_t>(below);
  }
  rays_.bin_first[bins] = static_cast<std::uint32_t>(n);  // the last bin ends with the last ray, included
}

// The rays of a scan from `pose`, their angles and the time written into `out`.
const FanRays& DepthFan::fan_rays(const Pose2& pose, double time, DepthScan& out) {
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  const Eigen::Vector2d& mount = depth_.mount;
  const Eigen::Vector2d origin =
      pose.p_W + Eigen::Vector2d(c * mount.x() - s * mount.y(), s * mount.x() + c * mount.y());
  const std::size_t rays = angles_.size();
  out.time = time;
  out.angle = angles_;
  out.range.resize(rays);
  rays_.origin = to_b2(origin);
  rays_.ends.resize(rays);
  for (std::size_t i = 0; i < rays; ++i) {
    const Eigen::Vector2d& d = directions_[i];
    const Eigen::Vector2d end =
        origin + depth_.max_range * Eigen::Vector2d(c * d.x() - s * d.y(), s * d.x() + c * d.y());
    rays_.ends[i] = to_b2(end);
  }
  return rays_;
}

// The ranges of `out` from the closest fractions of its rays.
void DepthFan::fan_ranges(const std::vector<float>& closest, DepthScan& out) const {
  for (std::size_t i = 0; i < closest.size(); ++i) {
    double range = std::numeric_limits<double>::infinity();
    if (closest[i] < 1.0f) {
      range = closest[i] * depth_.max_range;
      if (range < depth_.min_range) range = std::numeric_limits<double>::quiet_NaN();
    }
    out.range[i] = range;
  }
}

}  // namespace groundhog::sim::detail
