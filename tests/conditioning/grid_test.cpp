#include <limits>

#include <gtest/gtest.h>

#include <groundhog/conditioning/grid.h>

namespace groundhog::conditioning {
namespace {

const Grid kThesisGrid({0.0, 0.0}, 0.4, 10, 10);

// Table 5.1: the robot and its events fall in the cells centred at (1.00, 0.60), (0.60, 1.00), (1.00, 1.00).
TEST(Grid, CellsOfTable51) {
  const auto centre_of = [](double x, double y) { return kThesisGrid.center(*kThesisGrid.cell_of({x, y})); };
  EXPECT_TRUE(centre_of(0.91, 0.79).isApprox(Eigen::Vector2d(1.0, 0.6), 1e-12));
  EXPECT_TRUE(centre_of(0.7475, 0.9804).isApprox(Eigen::Vector2d(0.6, 1.0), 1e-12));
  EXPECT_TRUE(centre_of(0.9294, 1.0389).isApprox(Eigen::Vector2d(1.0, 1.0), 1e-12));
  EXPECT_TRUE(centre_of(1.0999, 0.9525).isApprox(Eigen::Vector2d(1.0, 1.0), 1e-12));
}

// A point off the grid, or not finite, has no cell.
TEST(Grid, PointsOffTheGridHaveNoCell) {
  EXPECT_FALSE(kThesisGrid.cell_of({-0.01, 1.0}).has_value());
  EXPECT_FALSE(kThesisGrid.cell_of({4.0, 1.0}).has_value());
  EXPECT_FALSE(kThesisGrid.cell_of({1.0, 1e300}).has_value());
  EXPECT_FALSE(kThesisGrid.cell_of({std::numeric_limits<double>::quiet_NaN(), 1.0}).has_value());
}

// The grid's origin is the corner of cell (0, 0), wherever it is.
TEST(Grid, HonoursItsOrigin) {
  const Grid grid({-2.0, 1.0}, 0.5, 8, 4);
  EXPECT_EQ(grid.cell_of({-2.0, 1.0}), (CellIndex{0, 0}));
  EXPECT_EQ(grid.cell_of({1.99, 2.99}), (CellIndex{7, 3}));
  EXPECT_TRUE(grid.center({7, 3}).isApprox(Eigen::Vector2d(1.75, 2.75), 1e-12));
}

// Linear indices are row-major and invertible.
TEST(Grid, LinearIndexRoundTrips) {
  const CellIndex cell{3, 7};
  EXPECT_EQ(kThesisGrid.linear(cell), 73);
  EXPECT_EQ(kThesisGrid.from_linear(73), cell);
}

}  // namespace
}  // namespace groundhog::conditioning
