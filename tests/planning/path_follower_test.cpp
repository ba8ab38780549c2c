#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <groundhog/planning/path_follower.h>
#include <groundhog/sim/diff_drive.h>

namespace groundhog::planning {
namespace {

constexpr double kDt = 1.0 / 60.0;  // the simulator's step [s]

// Distance from a point to a polyline (to its one point when it has one).
double distance_to_path(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& path) {
  double best = (p - path.front()).norm();
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Eigen::Vector2d ab = path[k] - path[k - 1];
    const double t =
        ab.squaredNorm() > 0.0 ? std::clamp((p - path[k - 1]).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (path[k - 1] + t * ab - p).norm());
  }
  return best;
}

// Points every 0.1 m from a to b, b included, a not: what the planner gives along a straight run.
void append_run(std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const int steps = static_cast<int>(std::lround((b - a).norm() / 0.1));
  for (int k = 1; k <= steps; ++k) path.push_back(a + (b - a) * (static_cast<double>(k) / steps));
}

struct Drive {
  bool reached = false;
  bool finite = true;
  double max_deviation = 0.0;  // from the path [m]
  double time = 0.0;           // until stopped at the goal [s]
  Pose2 pose;                  // where the robot stopped
};

// A unicycle driven by the follower through the Kobuki's drive limits, in steps of 1/60 s, until it has
// reached the goal and stopped, or time runs out.
Drive drive(PathFollower& follower, Pose2 pose, double max_time = 60.0) {
  const sim::DiffDrive base;
  sim::DriveCommand current;
  Drive result;
  for (double t = 0.0; t < max_time; t += kDt) {
    const sim::DriveCommand wanted = follower.command(pose);
    result.finite = result.finite && std::isfinite(wanted.v) && std::isfinite(wanted.omega);
    current = base.shape(wanted, current, kDt);
    pose.p_W += current.v * kDt * Eigen::Vector2d(std::cos(pose.theta), std::sin(pose.theta));
    pose.theta = wrap_angle(pose.theta + current.omega * kDt);
    result.max_deviation = std::max(result.max_deviation, distance_to_path(pose.p_W, follower.path()));
    if (follower.reached() && current.v == 0.0 && current.omega == 0.0) {
      result.reached = true;
      result.time = t;
      break;
    }
  }
  result.pose = pose;
  return result;
}

// Along an L-shaped path of planner-like points, the robot reaches the goal, stops within the tolerance,
// and never strays more than 0.2 m from the path.
TEST(PathFollower, DrivesAnLShapedPath) {
  std::vector<Eigen::Vector2d> path = {{0.0, 0.0}};
  append_run(path, {0.0, 0.0}, {3.0, 0.0});
  append_run(path, {3.0, 0.0}, {3.0, 3.0});
  PathFollower follower;
  follower.set_path(path);
  const Drive run = drive(follower, Pose2(0.0, 0.0, 0.0));
  ASSERT_TRUE(run.reached);
  EXPECT_TRUE(run.finite);
  EXPECT_LE((run.pose.p_W - path.back()).norm(), 0.15);
  EXPECT_LE(run.max_deviation, 0.2);
  EXPECT_LT(run.time, 20.0);  // 6 m at up to 0.5 m/s, slowing for the turn and the goal
}

// On a straight approach at full speed the robot stops short of the goal, within the tolerance, never past
// it.
TEST(PathFollower, StopsWithoutOvershooting) {
  std::vector<Eigen::Vector2d> path = {{0.0, 0.0}};
  append_run(path, {0.0, 0.0}, {4.0, 0.0});
  PathFollower follower;
  follower.set_path(path);
  const sim::DiffDrive base;
  sim::DriveCommand current;
  Pose2 pose(0.0, 0.0, 0.0);
  double furthest = 0.0;
  for (int step = 0; step < 60 * 30 && !(follower.reached() && current.v == 0.0); ++step) {
    current = base.shape(follower.command(pose), current, kDt);
    pose.p_W.x() += current.v * kDt;
    furthest = std::max(furthest, pose.x());
  }
  ASSERT_TRUE(follower.reached());
  EXPECT_LE(furthest, 4.0);
  EXPECT_GE(pose.x(), 4.0 - 0.15);
}

// Cruising straight along the path, the command is the cruising speed, with no turn.
TEST(PathFollower, CruisesOnAStraightPath) {
  PathFollower follower;
  follower.set_path({{0.0, 0.0}, {5.0, 0.0}});
  const sim::DriveCommand command = follower.command(Pose2(1.0, 0.0, 0.0));
  EXPECT_DOUBLE_EQ(command.v, 0.5);
  EXPECT_NEAR(command.omega, 0.0, 1e-12);
}

// A path behind the robot makes it turn on the spot, towards the side the path lies on.
TEST(PathFollower, RotatesInPlaceWhenThePathIsBehind) {
  PathFollower follower;
  follower.set_path({{0.0, 0.0}, {5.0, 0.0}});
  const sim::DriveCommand command = follower.command(Pose2(1.0, 0.0, 2.5));  // facing back, a little left
  EXPECT_EQ(command.v, 0.0);
  EXPECT_LT(command.omega, 0.0);  // turning right, the short way round
  EXPECT_DOUBLE_EQ(std::abs(command.omega), 2.0);
}

// A heading error below the rotate-in-place threshold slows the robot and turns it towards the path.
TEST(PathFollower, SlowsForHeadingErrors) {
  PathFollower follower;
  follower.set_path({{0.0, 0.0}, {5.0, 0.0}});
  const sim::DriveCommand command = follower.command(Pose2(1.0, 0.0, -0.6));
  EXPECT_GT(command.v, 0.0);
  EXPECT_LT(command.v, 0.5 * 0.8);
  EXPECT_GT(command.omega, 0.0);
  EXPECT_LE(command.omega, 2.0);
}

// docs/planning.md: the speed falls linearly with the heading error, from max_speed to min_speed_fraction of
// it at rotate_in_place. Off a straight path by a heading error e (the lookahead point e to the left), the
// speed is max_speed (1 - (1 - min_speed_fraction) e / rotate_in_place).
TEST(PathFollower, SpeedFallsLinearlyWithTheHeadingError) {
  const FollowerConfig config;
  for (const double e : {0.25, 0.5, 0.9}) {
    PathFollower follower(config);
    follower.set_path({{0.0, 0.0}, {5.0, 0.0}});
    const sim::DriveCommand command = follower.command(Pose2(1.0, 0.0, -e));
    EXPECT_NEAR(command.v,
                config.max_speed * (1.0 - (1.0 - config.min_speed_fraction) * e / config.rotate_in_place),
                1e-12)
        << e;
  }
}

// Near the goal the speed is at most sqrt(2 approach_decel d), d the path still to go: 0.2 m before it,
// sqrt(0.2) m/s with the default 0.5 m/s^2.
TEST(PathFollower, BrakesIntoTheGoal) {
  PathFollower follower;
  follower.set_path({{0.0, 0.0}, {1.0, 0.0}});
  const sim::DriveCommand command = follower.command(Pose2(0.8, 0.0, 0.0));
  EXPECT_NEAR(command.v, std::sqrt(2.0 * 0.5 * 0.2), 1e-12);
  EXPECT_NEAR(command.omega, 0.0, 1e-12);
}

// A turn sharper than max_turn_rate allows keeps its arc, slower: the turn rate is the limit and the speed
// the limit over the arc's curvature.
TEST(PathFollower, TurnRateLimitKeepsTheArc) {
  FollowerConfig config;
  config.lookahead = 0.1;
  PathFollower follower(config);
  follower.set_path({{0.0, 0.0}, {5.0, 0.0}});
  // The lookahead point (1.1, 0) is 0.1 ahead and 0.05 left: an arc of curvature 2 * 0.05 / 0.0125 = 8.
  const sim::DriveCommand command = follower.command(Pose2(1.0, -0.05, 0.0));
  EXPECT_DOUBLE_EQ(command.omega, config.max_turn_rate);
  EXPECT_NEAR(command.v, config.max_turn_rate / 8.0, 1e-9);
}

// Within the tolerance of the goal the follower stops, reports it, and nothing remains.
TEST(PathFollower, ReachedGivesZeroCommands) {
  PathFollower follower;
  follower.set_path({{0.0, 0.0}, {1.0, 0.0}});
  follower.command(Pose2(0.9, 0.05, 0.0));
  EXPECT_TRUE(follower.reached());
  const sim::DriveCommand command = follower.command(Pose2(0.0, 0.0, 0.0));
  EXPECT_EQ(command.v, 0.0);
  EXPECT_EQ(command.omega, 0.0);
  EXPECT_TRUE(follower.remaining().empty());
}

// The remaining path starts at the segment the robot is on, and shrinks as it goes.
TEST(PathFollower, RemainingShrinksWithProgress) {
  PathFollower follower;
  follower.set_path({{0.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}, {3.0, 0.0}});
  follower.command(Pose2(0.2, 0.0, 0.0));
  EXPECT_EQ(follower.remaining().size(), 4u);
  follower.command(Pose2(1.5, 0.1, 0.0));
  ASSERT_EQ(follower.remaining().size(), 3u);
  EXPECT_EQ(follower.remaining().front(), Eigen::Vector2d(1.0, 0.0));
  follower.set_path({{0.0, 0.0}, {1.0, 0.0}});
  EXPECT_EQ(follower.remaining().size(), 2u);  // a new path starts over
}

// A path of one point is driven to, with finite commands.
TEST(PathFollower, FollowsAOnePointPath) {
  PathFollower follower;
  follower.set_path({{1.0, 0.5}});
  const Drive run = drive(follower, Pose2(0.0, 0.0, 0.0));
  EXPECT_TRUE(run.finite);
  ASSERT_TRUE(run.reached);
  EXPECT_LE((run.pose.p_W - Eigen::Vector2d(1.0, 0.5)).norm(), 0.15);
}

// Repeated points (zero-length segments) anywhere, even all of them, give finite commands.
TEST(PathFollower, SurvivesRepeatedPoints) {
  PathFollower follower;
  follower.set_path({{0.0, 0.0}, {0.0, 0.0}, {1.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {1.0, 1.0}});
  const Drive run = drive(follower, Pose2(0.0, 0.0, 0.0));
  EXPECT_TRUE(run.finite);
  EXPECT_TRUE(run.reached);
  follower.set_path({{2.0, 2.0}, {2.0, 2.0}, {2.0, 2.0}});
  const sim::DriveCommand on_top = follower.command(Pose2(2.0, 2.0, 0.0));
  EXPECT_TRUE(std::isfinite(on_top.v) && std::isfinite(on_top.omega));
  EXPECT_TRUE(follower.reached());
}

// An empty path gives zero commands and is never reached.
TEST(PathFollower, EmptyPathStandsStill) {
  PathFollower follower;
  follower.set_path({});
  const sim::DriveCommand command = follower.command(Pose2(0.0, 0.0, 0.0));
  EXPECT_EQ(command.v, 0.0);
  EXPECT_EQ(command.omega, 0.0);
  EXPECT_FALSE(follower.reached());
  EXPECT_TRUE(follower.remaining().empty());
}

// A path that passes near itself is followed in order: the loop is not skipped.
TEST(PathFollower, DoesNotSkipALoop) {
  std::vector<Eigen::Vector2d> path = {{0.0, 0.0}};
  append_run(path, {0.0, 0.0}, {2.0, 0.0});
  append_run(path, {2.0, 0.0}, {2.0, 1.0});
  append_run(path, {2.0, 1.0}, {0.5, 1.0});
  append_run(path, {0.5, 1.0}, {0.5, 0.5});  // ends 0.5 m from where the path started
  PathFollower follower;
  follower.set_path(path);
  const Drive run = drive(follower, Pose2(0.0, 0.0, 0.0));
  ASSERT_TRUE(run.reached);
  EXPECT_GT(run.time, 8.0);  // 5 m of path at 0.5 m/s at best: the whole loop was driven
  EXPECT_LE(run.max_deviation, 0.2);
}

// Bad settings are named.
TEST(FollowerConfig, FindsProblems) {
  EXPECT_FALSE(find_problem(FollowerConfig{})) << find_problem(FollowerConfig{}).message();
  FollowerConfig config;
  config.lookahead = 0.0;
  EXPECT_EQ(find_problem(config).message(), "lookahead: must be in [0.05, 10], not 0");
  config = {};
  config.goal_tolerance = -1.0;
  EXPECT_EQ(find_problem(config).message(), "goal_tolerance: must be in [0.01, 10], not -1");
  config = {};
  config.min_speed_fraction = 1.5;
  EXPECT_EQ(find_problem(config).message(), "min_speed_fraction: must be in (0, 1], not 1.5");
}

}  // namespace
}  // namespace groundhog::planning
