#include "map_rects.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace groundhog::sim::detail {

bool ray_cast_rect(const MapRect& rect, const b2Vec2& p, const b2Vec2& q, float max_fraction,
                   float& fraction) {
  // b2PolygonShape::SetAsBox's vertices and normals, then b2PolygonShape::RayCast, operation for operation.
  // The static body's transform is the identity, as is SetAsBox's turn by 0 (sin 0 = 0, cos 0 = 1).
  b2Transform xf;
  xf.SetIdentity();
  b2Transform box;
  box.p.Set(rect.cx, rect.cy);
  box.q.SetIdentity();
  const b2Vec2 vertices[4] = {b2Mul(box, b2Vec2(-rect.hx, -rect.hy)), b2Mul(box, b2Vec2(rect.hx, -rect.hy)),
                              b2Mul(box, b2Vec2(rect.hx, rect.hy)), b2Mul(box, b2Vec2(-rect.hx, rect.hy))};
  const b2Vec2 normals[4] = {b2Mul(box.q, b2Vec2(0.0f, -1.0f)), b2Mul(box.q, b2Vec2(1.0f, 0.0f)),
                             b2Mul(box.q, b2Vec2(0.0f, 1.0f)), b2Mul(box.q, b2Vec2(-1.0f, 0.0f))};
  const b2Vec2 p1 = b2MulT(xf.q, p - xf.p);
  const b2Vec2 p2 = b2MulT(xf.q, q - xf.p);
  const b2Vec2 d = p2 - p1;
  float lower = 0.0f;
  float upper = max_fraction;
  int index = -1;
  for (int i = 0; i < 4; ++i) {
    const float numerator = b2Dot(normals[i], vertices[i] - p1);
    const float denominator = b2Dot(normals[i], d);
    if (denominator == 0.0f) {
      if (numerator < 0.0f) return false;
    } else if (denominator < 0.0f && numerator < lower * denominator) {
      lower = numerator / denominator;
      index = i;
    } else if (denominator > 0.0f && numerator < upper * denominator) {
      upper = numerator / denominator;
    }
    if (upper < lower) return false;
  }
  if (index < 0) return false;
  fraction = lower;
  return true;
}

MapRects::MapRects(const std::vector<Rect>& rects, double cell) {
  rects_.reserve(rects.size());
  Eigen::AlignedBox2d bounds;
  for (const Rect& rect : rects) {
    const Eigen::Vector2d half = 0.5 * (rect.max - rect.min);
    const Eigen::Vector2d center = 0.5 * (rect.min + rect.max);
    rects_.push_back({static_cast<float>(center.x()), static_cast<float>(center.y()),
                      static_cast<float>(half.x()), static_cast<float>(half.y())});
    bounds.extend(rect.min);
    bounds.extend(rect.max);
  }
  stamp_.assign(rects_.size(), 0);
  if (rects_.empty()) return;
  // Buckets of 16 cells: a query near the robot reads a few, each listing a few dozen rectangles; coarser
  // where there would be many more buckets than rectangles.
  const Eigen::Vector2d lo = bounds.min() - Eigen::Vector2d::Constant(2.0 * kMargin);
  const Eigen::Vector2d extent = bounds.max() - lo + Eigen::Vector2d::Constant(2.0 * kMargin);
  side_ = 16.0 * cell;
  const double most = std::max(262144.0, 8.0 * static_cast<double>(rects_.size()));
  while (std::ceil(extent.x() / side_) * std::ceil(extent.y() / side_) > most) side_ *= 2.0;
  origin_x_ = lo.x();
  origin_y_ = lo.y();
  nx_ = static_cast<int>(std::ceil(extent.x() / side_));
  ny_ = static_cast<int>(std::ceil(extent.y() / side_));
  const auto bucket_range = [&](const MapRect& r, int& i0, int& i1, int& j0, int& j1) {
    i0 = std::clamp(static_cast<int>(std::floor((r.cx - r.hx - kMargin - origin_x_) / side_)), 0, nx_ - 1);
    i1 = std::clamp(static_cast<int>(std::floor((r.cx + r.hx + kMargin - origin_x_) / side_)), 0, nx_ - 1);
    j0 = std::clamp(static_cast<int>(std::floor((r.cy - r.hy - kMargin - origin_y_) / side_)), 0, ny_ - 1);
    j1 = std::clamp(static_cast<int>(std::floor((r.cy + r.hy + kMargin - origin_y_) / side_)), 0, ny_ - 1);
  };
  begin_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  for (const MapRect& r : rects_) {
    int i0, i1, j0, j1;
    bucket_range(r, i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) ++begin_[static_cast<std::size_t>(j) * nx_ + i + 1];
    }
  }
  for (std::size_t b = 1; b < begin_.size(); ++b) begin_[b] += begin_[b - 1];
  ids_.resize(begin_.back());
  std::vector<std::uint32_t> fill(begin_.begin(), begin_.end() - 1);
  for (std::uint32_t k = 0; k < rects_.size(); ++k) {
    int i0, i1, j0, j1;
    bucket_range(rects_[k], i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) ids_[fill[static_cast<std::size_t>(j) * nx_ + i]++] = k;
    }
  }
}

b2PolygonShape MapRects::shape(std::uint32_t k) const {
  const MapRect& r = rects_[k];
  b2PolygonShape shape;
  shape.SetAsBox(r.hx, r.hy, b2Vec2(r.cx, r.cy), 0.0f);
  return shape;
}

void MapRects::next_epoch() const {
  if (++epoch_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    epoch_ = 1;
  }
}

void MapRects::query(const b2Vec2& lo, const b2Vec2& hi, float grow, std::vector<std::uint32_t>& out) const {
  if (rects_.empty()) return;
  next_epoch();
  const auto index = [&](double x, double origin, int n) {
    return std::clamp(static_cast<int>(std::floor((x - origin) / side_)), 0, n - 1);
  };
  const int i0 = index(static_cast<double>(lo.x) - grow, origin_x_, nx_);
  const int i1 = index(static_cast<double>(hi.x) + grow, origin_x_, nx_);
  const int j0 = index(static_cast<double>(lo.y) - grow, origin_y_, ny_);
  const int j1 = index(static_cast<double>(hi.y) + grow, origin_y_, ny_);
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const std::size_t bucket = static_cast<std::size_t>(j) * nx_ + i;
      for (std::uint32_t b = begin_[bucket]; b < begin_[bucket + 1]; ++b) {
        const std::uint32_t k = ids_[b];
        if (stamp_[k] == epoch_) continue;
        stamp_[k] = epoch_;
        const MapRect& r = rects_[k];
        if (r.cx + r.hx + grow < lo.x || r.cx - r.hx - grow > hi.x || r.cy + r.hy + grow < lo.y ||
            r.cy - r.hy - grow > hi.y)
          continue;
        out.push_back(k);
      }
    }
  }
}

}  // namespace groundhog::sim::detail
