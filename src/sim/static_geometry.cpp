#include <cstdint>

#include <groundhog/sim/static_geometry.h>

namespace groundhog::sim {

std::vector<Rect> merge_blocked_cells(const OccupancyGrid& grid, bool unknown_blocks) {
  const int width = grid.width();
  const int height = grid.height();
  const auto at = [width](int i, int j) { return static_cast<std::size_t>(j) * width + i; };

  // blocked_run[at(i, j)]: how many blocked cells in a row start at (i, j) going right, so that checking
  // whether a whole run is blocked in another row costs one look-up.
  std::vector<std::int32_t> blocked_run(static_cast<std::size_t>(width) * height, 0);
  for (int j = 0; j < height; ++j) {
    std::int32_t run = 0;
    for (int i = width - 1; i >= 0; --i) {
      const Occupancy cell = grid.at(i, j);
      const bool blocked = cell == Occupancy::kOccupied || (unknown_blocks && cell == Occupancy::kUnknown);
      run = blocked ? run + 1 : 0;
      blocked_run[at(i, j)] = run;
    }
  }

  // Rows are scanned from the bottom, so a rectangle that covers a cell above the current row also covers
  // the cell of that column in the current row. Cells above a run that is still uncovered are therefore
  // uncovered too, and growing a run upwards needs to ask only whether they are blocked.
  std::vector<std::uint8_t> covered(static_cast<std::size_t>(width) * height, 0);
  std::vector<Rect> rects;
  const Eigen::Vector2d& origin = grid.origin();
  const double resolution = grid.resolution();
  for (int j = 0; j < height; ++j) {
    int i = 0;
    while (i < width) {
      if (blocked_run[at(i, j)] == 0 || covered[at(i, j)] != 0) {
        ++i;
        continue;
      }
      int end = i + 1;  // one past the run's last column
      while (end < width && blocked_run[at(end, j)] != 0 && covered[at(end, j)] == 0) ++end;
      const int run = end - i;
      int top = j + 1;  // one past the rectangle's last row
      while (top < height && blocked_run[at(i, top)] >= run) ++top;
      for (int row = j; row < top; ++row) {
        for (int column = i; column < end; ++column) covered[at(column, row)] = 1;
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
