#pragma once

#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include <groundhog/conditioning/event.h>
#include <groundhog/conditioning/grid.h>
#include <groundhog/core/pose2.h>
#include <groundhog/core/week_time.h>

namespace groundhog::conditioning {

/// What an update did; each model documents which it reports (docs/models.md).
enum class UpdateKind : std::uint8_t { kIncrease, kDecrease, kErase };
inline constexpr int kUpdateKindCount = 3;

/// "increase", "decrease", "erase".
const char* update_kind_name(UpdateKind kind);

/// One change of what a model remembers, as it reports it.
struct Update {
  UpdateKind kind = UpdateKind::kIncrease;
  WeekTime time;  ///< the tick's time
  /// The hour of the layer or cue changed; empty for a cue of every hour.
  std::optional<int> hour;
  /// The weekday of the layer or cue changed, when the model keys by weekday.
  std::optional<Weekday> weekday;
  /// The key (LearningModel::map_key) of the map of the change's moment, which it alters (it may alter
  /// others too: a place cue is every hour's).
  std::int64_t map_key = 0;
  CellIndex cell;
  /// The event that raised V, or the stored entry whose beta lowered it; empty for an erase, which forgets
  /// every entry of the cell and layer at once.
  std::optional<EventType> event;
  double v_before = 0.0;
  double v_after = 0.0;
  /// For an increase the pose eq. 4.2 was applied to (the tick's or the sensed one, as
  /// ConditioningConfig::event_pose says); else the robot's pose at the tick.
  Pose2 robot;
  std::optional<Eigen::Vector2d> event_position;  ///< [m], for increases only
  std::optional<WeekTime> sensed;                 ///< when the event was sensed, for increases only
};

/// Receives every update, so that front ends can log them without the core knowing about files.
class UpdateListener {
 public:
  virtual ~UpdateListener() = default;
  virtual void on_update(const Update& update) = 0;
};

}  // namespace groundhog::conditioning
