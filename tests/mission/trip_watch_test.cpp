#include <vector>

#include <gtest/gtest.h>

#include <groundhog/mission/trip_watch.h>

namespace groundhog::mission {
namespace {

using conditioning::CellIndex;
using conditioning::EventType;
using Placed = std::pair<EventType, CellIndex>;

// Ticks once a second from t0 to t1 [s], the robot at x(t) on the x axis, no events.
void drive(TripWatch& watch, double t0, double t1, double (*x)(double)) {
  for (double t = t0; t <= t1; t += 1.0) watch.on_tick(t, {x(t), 0.0}, {});
}

double standing(double) { return 3.0; }
double crawling(double t) { return 0.02 * t; }  // 1.2 m a minute: slow, but under way
double rocking(double t) { return 3.0 + 0.4 * (static_cast<int>(t) % 2); }

// The defaults docs/missions.md gives: 5 events in one cell, 0.5 m over the last 60 s.
TEST(TripWatch, DefaultsAreTheDocumentedOnes) {
  const MissionConfig config;
  EXPECT_EQ(config.hurt_repeatedly, 5);
  EXPECT_EQ(config.stuck_distance, 0.5);
  EXPECT_EQ(config.stuck_window, 60.0);
}

TEST(TripWatch, StandingStillAMinuteIsStuck) {
  TripWatch watch{MissionConfig{}};
  watch.begin();
  drive(watch, 0.0, 120.0, crawling);
  drive(watch, 121.0, 181.0, standing);
  EXPECT_EQ(watch.why_timed_out(), ErrandStatus::kStuck);
}

// Backing off and driving on in the same place is stuck too.
TEST(TripWatch, RockingInPlaceIsStuck) {
  TripWatch watch{MissionConfig{}};
  watch.begin();
  drive(watch, 0.0, 300.0, rocking);
  EXPECT_EQ(watch.why_timed_out(), ErrandStatus::kStuck);
}

TEST(TripWatch, SlowButMovingIsTimedOut) {
  TripWatch watch{MissionConfig{}};
  watch.begin();
  drive(watch, 0.0, 600.0, crawling);
  EXPECT_EQ(watch.why_timed_out(), ErrandStatus::kTimedOut);
}

// A trip shorter than the window cannot be told stuck.
TEST(TripWatch, ShortTripIsTimedOut) {
  TripWatch watch{MissionConfig{}};
  watch.begin();
  drive(watch, 0.0, 30.0, standing);
  EXPECT_EQ(watch.why_timed_out(), ErrandStatus::kTimedOut);
}

// Five bumps in one cell are hurt again and again, even when the robot also ends stuck; four are not.
TEST(TripWatch, MoreThanFiveEventsInOneCellIsHurtRepeatedly) {
  TripWatch watch{MissionConfig{}};
  watch.begin();
  const std::vector<Placed> bump = {{EventType::kHitFront, {4, 2}}};
  for (int i = 0; i < 4; ++i) watch.on_tick(i, {3.0, 0.0}, bump);
  drive(watch, 5.0, 100.0, standing);
  EXPECT_EQ(watch.why_timed_out(), ErrandStatus::kStuck);
  watch.on_tick(101.0, {3.0, 0.0}, bump);
  EXPECT_EQ(watch.why_timed_out(), ErrandStatus::kHurtRepeatedly);
}

// Events of other kinds or in other cells are counted apart.
TEST(TripWatch, EventsCountPerKindAndCell) {
  TripWatch watch{MissionConfig{}};
  watch.begin();
  for (int i = 0; i < 4; ++i) {
    const std::vector<Placed> events = {
        {EventType::kHitFront, {4, 2}}, {EventType::kHitLeft, {4, 2}}, {EventType::kHitFront, {5, 2}}};
    watch.on_tick(i, {3.0 + i, 0.0}, events);
  }
  EXPECT_EQ(watch.why_timed_out(), ErrandStatus::kTimedOut);
}

TEST(TripWatch, BeginForgetsTheLastTrip) {
  TripWatch watch{MissionConfig{}};
  watch.begin();
  const std::vector<Placed> bump = {{EventType::kDanger, {1, 1}}};
  for (int i = 0; i < 6; ++i) watch.on_tick(i, {3.0, 0.0}, bump);
  ASSERT_EQ(watch.why_timed_out(), ErrandStatus::kHurtRepeatedly);
  watch.begin();
  drive(watch, 10.0, 20.0, crawling);
  EXPECT_EQ(watch.why_timed_out(), ErrandStatus::kTimedOut);
}

}  // namespace
}  // namespace groundhog::mission
