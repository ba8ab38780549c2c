#include <algorithm>

#include <groundhog/mission/trip_watch.h>

namespace groundhog::mission {

void TripWatch::begin() {
  recent_.clear();
  hurts_.clear();
  most_hurts_ = 0;
}

void TripWatch::on_tick(double t, const Eigen::Vector2d& position,
                        std::span<const std::pair<conditioning::EventType, conditioning::CellIndex>> placed) {
  recent_.emplace_back(t, position);
  // Keep the one tick at or before the window's start, so that a full window can be told from a short trip.
  while (recent_.size() > 1 && recent_[1].first <= t - stuck_window_) recent_.pop_front();
  for (const auto& [type, cell] : placed)
    most_hurts_ = std::max(most_hurts_, ++hurts_[{conditioning::index_of(type), cell}]);
}

ErrandStatus TripWatch::why_timed_out() const {
  if (hurt_repeatedly()) return ErrandStatus::kHurtRepeatedly;
  if (recent_.empty() || recent_.back().first - recent_.front().first < stuck_window_)
    return ErrandStatus::kTimedOut;
  const Eigen::Vector2d& end = recent_.back().second;
  const bool stayed = std::all_of(recent_.begin(), recent_.end(), [&](const auto& tick) {
    return (tick.second - end).norm() <= stuck_distance_;
  });
  return stayed ? ErrandStatus::kStuck : ErrandStatus::kTimedOut;
}

}  // namespace groundhog::mission
