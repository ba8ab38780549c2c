#pragma once

// What world.cpp, depth_fan.cpp and people.cpp share of Box2D: vectors to and from Eigen, and the kind of
// thing a fixture belongs to (the depth fan reads it back), so that the three agree on one definition;
// private to the sim module.

#include <cstdint>

#include <Eigen/Core>
#include <box2d/box2d.h>

namespace groundhog::sim::detail {

// What a fixture belongs to, kept in its user data for the sensors. kMap: one of the map's rectangles, which
// the depth fan reads from MapRects instead.
enum class FixtureKind : std::uintptr_t { kStatic = 1, kBox, kPerson, kRobot, kMap };

inline b2Vec2 to_b2(const Eigen::Vector2d& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y())};
}
inline Eigen::Vector2d from_b2(const b2Vec2& p) { return {p.x, p.y}; }

inline FixtureKind kind_of(b2Fixture* fixture) {
  return static_cast<FixtureKind>(fixture->GetUserData().pointer);
}

inline b2FixtureDef fixture_def(const b2Shape* shape, FixtureKind kind, float density = 0.0f) {
  b2FixtureDef def;
  def.shape = shape;
  def.density = density;
  def.friction = 0.3f;
  def.restitution = 0.0f;
  def.userData.pointer = static_cast<std::uintptr_t>(kind);
  return def;
}

}  // namespace groundhog::sim::detail
