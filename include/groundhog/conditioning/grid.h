#pragma once

#include <cstdint>
#include <optional>

#include <Eigen/Core>

namespace groundhog::conditioning {

/// A cell of the conditioning grid: column x, row y, counted from the grid's origin.
struct CellIndex {
  std::int32_t x = 0;
  std::int32_t y = 0;

  friend bool operator==(const CellIndex&, const CellIndex&) = default;
  friend auto operator<=>(const CellIndex& a, const CellIndex& b) {
    return a.y != b.y ? a.y <=> b.y : a.x <=> b.x;
  }
};

/// The square cells V is kept in: 0.40 m by default, about a person's width (4.2).
class Grid {
 public:
  /// origin [m] is the corner of cell (0, 0); cell_size [m] > 0; cols, rows >= 1.
  Grid(Eigen::Vector2d origin, double cell_size, std::int32_t cols, std::int32_t rows);

  const Eigen::Vector2d& origin() const { return origin_; }
  double cell_size() const { return cell_size_; }
  std::int32_t cols() const { return cols_; }
  std::int32_t rows() const { return rows_; }
  std::int64_t cell_count() const { return static_cast<std::int64_t>(cols_) * rows_; }

  bool contains(CellIndex cell) const {
    return cell.x >= 0 && cell.y >= 0 && cell.x < cols_ && cell.y < rows_;
  }
  /// The cell a world point [m] lies in, or nothing when it is off the grid.
  std::optional<CellIndex> cell_of(const Eigen::Vector2d& p_W) const;
  /// The centre of a cell [m].
  Eigen::Vector2d center(CellIndex cell) const;
  /// A dense index (row-major), for cells that the grid contains.
  std::int64_t linear(CellIndex cell) const { return static_cast<std::int64_t>(cell.y) * cols_ + cell.x; }
  CellIndex from_linear(std::int64_t index) const {
    return {static_cast<std::int32_t>(index % cols_), static_cast<std::int32_t>(index / cols_)};
  }

  friend bool operator==(const Grid&, const Grid&) = default;

 private:
  Eigen::Vector2d origin_;
  double cell_size_;
  std::int32_t cols_;
  std::int32_t rows_;
};

}  // namespace groundhog::conditioning
