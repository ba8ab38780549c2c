#include <algorithm>

#include <box2d/box2d.h>

#include <groundhog/sim/map_fixtures.h>
#include <groundhog/sim/static_geometry.h>

#include "box2d_glue.h"
#include "map_rects.h"

namespace groundhog::sim {

MapFixtures::MapFixtures(const WorldConfig& world, b2Body* ground, const Eigen::Vector2d& robot)
    : rects_(std::make_unique<detail::MapRects>()), ground_(ground), lazy_(world.lazy_map_fixtures) {
  bounds_.setEmpty();
  if (!world.map) return;
  *rects_ = detail::MapRects(merge_blocked_cells(*world.map, world.unknown_space == UnknownSpace::kSolid),
                             world.map->resolution());
  b2Transform identity;
  identity.SetIdentity();
  const auto n = static_cast<std::uint32_t>(rects_->rects().size());
  for (std::uint32_t k = 0; k < n; ++k) {
    const b2PolygonShape shape = rects_->shape(k);
    b2AABB box;
    shape.ComputeAABB(&box, identity, 0);
    bounds_.extend(detail::from_b2(box.lowerBound));
    bounds_.extend(detail::from_b2(box.upperBound));
  }
  if (!lazy_) {
    for (std::uint32_t k = 0; k < n; ++k) {
      const b2PolygonShape shape = rects_->shape(k);
      const b2FixtureDef def = detail::fixture_def(&shape, detail::FixtureKind::kMap);
      ground_->CreateFixture(&def);
    }
    eager_count_ = static_cast<int>(n);
    return;
  }
  fixture_.assign(n, nullptr);
  follow(robot);
}

MapFixtures::~MapFixtures() = default;

void MapFixtures::create(std::uint32_t k) {
  const b2PolygonShape shape = rects_->shape(k);
  const b2FixtureDef def = detail::fixture_def(&shape, detail::FixtureKind::kMap);
  fixture_[k] = ground_->CreateFixture(&def);
  live_.push_back(k);
}

bool MapFixtures::follow(const Eigen::Vector2d& robot) {
  if (!lazy_ || rects_->empty()) return false;
  if (centred_ && (robot - centre_).squaredNorm() <= kRecentre * kRecentre) return false;
  centred_ = true;
  centre_ = robot;
  bool changed = false;
  // Those beyond kKeep go: nothing within 2 m of the robot, so no contact of its.
  const auto far = [&](std::uint32_t k) {
    const detail::MapRect& r = rects_->rects()[k];
    return std::abs(r.cx - centre_.x()) - r.hx > kKeep || std::abs(r.cy - centre_.y()) - r.hy > kKeep;
  };
  std::size_t kept = 0;
  for (const std::uint32_t k : live_) {
    if (far(k)) {
      ground_->DestroyFixture(fixture_[k]);
      fixture_[k] = nullptr;
      changed = true;
    } else {
      live_[kept++] = k;
    }
  }
  live_.resize(kept);
  near_.clear();
  const auto grow = static_cast<float>(kCreate);
  const b2Vec2 c = detail::to_b2(centre_);
  rects_->query(c, c, grow, near_);
  // In the map's order, so that where they are made does not depend on the buckets' order.
  std::sort(near_.begin(), near_.end());
  for (const std::uint32_t k : near_) {
    if (fixture_[k] != nullptr) continue;
    create(k);
    changed = true;
  }
  return changed;
}

std::size_t MapFixtures::rect_count() const { return rects_->rects().size(); }

int MapFixtures::fixture_count() const { return lazy_ ? static_cast<int>(live_.size()) : eager_count_; }

bool MapFixtures::has_fixture(std::uint32_t k) const { return !lazy_ || fixture_[k] != nullptr; }

}  // namespace groundhog::sim
