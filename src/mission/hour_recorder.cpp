#include <groundhog/mission/hour_recorder.h>

namespace groundhog::mission {

void HourRecorder::on_event(const PlacedEvent& e) { events_[e.tick.hour()].push_back(e); }

void HourRecorder::on_progress(double t, const DayStats& today, const sim::Simulation& sim) {
  // The day is today's, not t's: the day's last tick falls at the next midnight.
  day_ = today.day;
  weekday_ = today.weekday;
  const int hour = sim.world().calendar().at(t).hour();
  const Pose2 pose = sim.true_pose();
  std::vector<Eigen::Vector2d>& trail = trail_[hour];
  if (trail.empty() || (trail.back() - pose.p_W).norm() > kTrailStep) trail.push_back(pose.p_W);
  last_pose_[hour] = pose;
  const std::span<const sim::PersonState> people = sim.world().people();
  people_[hour].assign(people.begin(), people.end());

  const std::vector<sim::BoxConfig>& configs = sim.config().world.boxes;
  boxes_.clear();
  for (std::size_t i = 0; i < configs.size(); ++i) {
    const int index = static_cast<int>(i);
    if (const std::optional<Pose2> at = sim.world().box_placement(index))
      boxes_.push_back({{index, *at, configs[i].size}, configs[i].window});
  }
}

void HourRecorder::on_day_end() {
  for (auto& points : trail_) points.clear();
  for (auto& events : events_) events.clear();
  last_pose_.fill(std::nullopt);
  for (auto& people : people_) people.clear();
}

std::vector<sim::BoxState> HourRecorder::boxes(int hour) const {
  const WeekTime middle{day_, weekday_, (hour + 0.5) * kSecondsPerHour};
  std::vector<sim::BoxState> present;
  for (const PlacedBox& box : boxes_) {
    if (box.window.active(middle)) present.push_back(box.state);
  }
  return present;
}

}  // namespace groundhog::mission
