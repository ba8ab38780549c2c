#include <cstdint>

#include <groundhog/sim/static_geometry.h>

namespace groundhog::sim {

std::vector<Rect> merge_blocked_cells(const OccupancyGrid& grid, bool unknown_blocks) {
  const int width = grid.width();
  const int height = grid.height();
  const auto at = [width](int i, int j) { return static_cast<std::size_t>(j) * width + i; };
  const auto blocked = [&](int i, int j) {
    const Occupancy cell = grid.at(i, j);
    return cell == Occupancy::kOccupied || (unknown_blocks && cell == Occupancy::kUnknown);
  };
  // Whether the cells [i, end) of row j are all blocked.
  const auto row_blocked = [&](int i, int end, int j) {
    for (int column = i; column < end; ++column) {
      if (!blocked(column, j)) return false;
    }
    return true;
  };

  // Rows are scanned from the bottom, so a rectangle that covers a cell above the current row also covers
  // the cell of that column in the current row. Cells above a run that is still uncovered are therefore
  // uncovered too, and growing a run upwards needs to ask only whether they are blocked. One bit a cell:
  // a map of millions of cells needs no more than that beside its own copy.
  std::vector<bool> covered(static_cast<std::size_t>(width) * height, false);
  std::vector<Rect> rects;
  const Eigen::Vector2d& origin = grid.origin();
  const double resolution = grid.resolution();
  for (int j = 0; j < height; ++j) {
    int i = 0;
    while (i < width) {
      if (!blocked(i, j) || covered[at(i, j)]) {
        ++i;
        continue;
      }
      int end = i + 1;  // one past the run's last column
      while (end < width && blocked(end, j) && !covered[at(end, j)]) ++end;
      int top = j + 1;  // one past the rectangle's last row
      while (top < height && row_blocked(i, end, top)) ++top;
      for (int row = j; row < top; ++row) {
        for (int column = i; column < end; ++column) covered[at(column, row)] = true;
      }
      rects.push_back(
          {origin + resolution * Eigen::Vector2d(i, j), origin + resolution * Eigen::Vector2d(end, top)});
      i = end;
    }
  }
  return rects;
}

MapSummary summarize_map(const OccupancyGrid& map, bool unknown_blocks) {
  return {map.count(Occupancy::kFree), map.count(Occupancy::kOccupied), map.count(Occupancy::kUnknown),
          merge_blocked_cells(map, unknown_blocks).size()};
}

}  // namespace groundhog::sim
