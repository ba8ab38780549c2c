#pragma once

#include <optional>

#include <Eigen/Core>

#include <groundhog/conditioning/event.h>
#include <groundhog/conditioning/grid.h>
#include <groundhog/core/pose2.h>
#include <groundhog/core/week_time.h>

namespace groundhog::conditioning {

enum class UpdateKind { kIncrease, kDecrease, kErase };

/// "increase", "decrease", "erase".
const char* update_kind_name(UpdateKind kind);

/// One change of V, as the conditioning unit reports it.
struct Update {
  UpdateKind kind = UpdateKind::kIncrease;
  WeekTime time;  ///< the tick's time
  int layer = 0;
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
