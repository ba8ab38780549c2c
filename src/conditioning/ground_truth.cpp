#include <algorithm>
#include <cassert>
#include <cmath>

#include <Eigen/Geometry>

#include <groundhog/conditioning/ground_truth.h>
#include <groundhog/core/geometry.h>

namespace groundhog::conditioning {
namespace {

// From a region's shape, before its radius, to a cell's square [m].
double distance_to_cell(const HarmRegion& region, const Eigen::AlignedBox2d& cell) {
  const std::vector<Eigen::Vector2d>& p = region.points;
  if (region.closed && p.size() >= 3 && point_in_polygon(cell.center(), p)) return 0.0;
  if (p.size() == 1) return (p[0] - p[0].cwiseMax(cell.min()).cwiseMin(cell.max())).norm();
  double nearest = std::numeric_limits<double>::infinity();
  const std::size_t sides = region.closed ? p.size() : p.size() - 1;
  for (std::size_t k = 0; k < sides; ++k)
    nearest = std::min(nearest, distance_segment_to_box(p[k], p[(k + 1) % p.size()], cell));
  return nearest;
}

}  // namespace

GroundTruth::GroundTruth(const Grid& grid, std::vector<HarmRegion> regions, double robot_radius)
    : grid_(grid), regions_(std::move(regions)) {
  assert(robot_radius >= 0.0);
  for (const HarmRegion& region : regions_) {
    assert(!region.points.empty() && region.radius >= 0.0);
    const double reach = region.radius + robot_radius;
    Eigen::AlignedBox2d bounds;
    for (const Eigen::Vector2d& q : region.points) bounds.extend(q);
    const double s = grid_.cell_size();
    // The cells whose squares come within reach of the shape's bounds, clipped to the grid.
    const auto index = [&](double v, double o, std::int32_t n) {
      return std::clamp(static_cast<std::int32_t>(std::floor((v - o) / s)), std::int32_t{0}, n - 1);
    };
    const std::int32_t x0 = index(bounds.min().x() - reach, grid_.origin().x(), grid_.cols());
    const std::int32_t x1 = index(bounds.max().x() + reach, grid_.origin().x(), grid_.cols());
    const std::int32_t y0 = index(bounds.min().y() - reach, grid_.origin().y(), grid_.rows());
    const std::int32_t y1 = index(bounds.max().y() + reach, grid_.origin().y(), grid_.rows());
    std::vector<std::int64_t> cells;
    for (std::int32_t y = y0; y <= y1; ++y) {
      for (std::int32_t x = x0; x <= x1; ++x) {
        const Eigen::Vector2d lo = grid_.origin() + s * Eigen::Vector2d(x, y);
        if (distance_to_cell(region, Eigen::AlignedBox2d(lo, lo + Eigen::Vector2d(s, s))) <= reach)
          cells.push_back(grid_.linear({x, y}));
      }
    }
    region_cells_.push_back(std::move(cells));
  }
}

std::vector<CellIndex> GroundTruth::cells(std::int64_t day, Weekday weekday, double from, double to) const {
  std::vector<std::int64_t> linear;
  for (std::size_t i = 0; i < regions_.size(); ++i) {
    const HarmRegion& r = regions_[i];
    if (!r.window.on_day(day, weekday) || r.window.to <= from || r.window.from >= to) continue;
    linear.insert(linear.end(), region_cells_[i].begin(), region_cells_[i].end());
  }
  std::sort(linear.begin(), linear.end());
  linear.erase(std::unique(linear.begin(), linear.end()), linear.end());
  std::vector<CellIndex> out;
  out.reserve(linear.size());
  for (const std::int64_t k : linear) out.push_back(grid_.from_linear(k));
  return out;
}

std::vector<CellIndex> GroundTruth::cells_in_hour(const WeekTime& when) const {
  const double start = when.hour() * kSecondsPerHour;
  return cells(when.day, when.weekday, start, start + kSecondsPerHour);
}

}  // namespace groundhog::conditioning
