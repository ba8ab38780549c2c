#include <vector>

#include <gtest/gtest.h>

#include <groundhog/core/geometry.h>

namespace groundhog {
namespace {

// A point's distance to a polygon is 0 inside it and to its nearest side outside, a corner included.
TEST(Geometry, DistanceToAPolygonIsToItsNearestSide) {
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_EQ(distance_to_polygon({1.0, 1.0}, square), 0.0);
  EXPECT_DOUBLE_EQ(distance_to_polygon({1.0, -0.5}, square), 0.5);
  EXPECT_DOUBLE_EQ(distance_to_polygon({2.3, 2.4}, square), 0.5);
  EXPECT_DOUBLE_EQ(distance_to_segment({3.0, 4.0}, {0.0, 0.0}, {0.0, 0.0}), 5.0);  // a segment of no length
}

// A segment meets a box when an end lies in it or it crosses the box with both ends outside.
TEST(Geometry, SegmentCrossingABoxIsAtNoDistance) {
  const Eigen::AlignedBox2d box(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1));
  EXPECT_EQ(distance_segment_to_box({0.5, 0.5}, {3.0, 3.0}, box), 0.0);
  EXPECT_EQ(distance_segment_to_box({-1.0, 0.5}, {2.0, 0.5}, box), 0.0);   // through, ends outside
  EXPECT_EQ(distance_segment_to_box({-1.0, 2.0}, {2.0, -1.0}, box), 0.0);  // across a corner's diagonal
}

// Apart, the distance is the nearest of a segment's ends to the box or of a corner to the segment: 3-4-5
// from the corner (1, 1) to the end (4, 5), 0.5 from the side to a segment parallel to it.
TEST(Geometry, SegmentApartFromABoxIsAtItsNearestPoint) {
  const Eigen::AlignedBox2d box(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1));
  EXPECT_DOUBLE_EQ(distance_segment_to_box({4.0, 5.0}, {6.0, 9.0}, box), 5.0);
  EXPECT_DOUBLE_EQ(distance_segment_to_box({-2.0, 1.5}, {3.0, 1.5}, box), 0.5);
  // The corner (1, 0) is nearest to a segment slanting past it: from (2, -1) to (2, 1), 1 away.
  EXPECT_DOUBLE_EQ(distance_segment_to_box({2.0, -1.0}, {2.0, 1.0}, box), 1.0);
}

}  // namespace
}  // namespace groundhog
