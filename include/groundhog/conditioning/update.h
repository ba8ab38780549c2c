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
  EventType event = EventType::kHitFront;  ///< the event that raised V, or the stored entry that lowered it
  double v_before = 0.0;
  double v_after = 0.0;
  Pose2 robot;                                    ///< the robot's pose at the tick
  std::optional<Eigen::Vector2d> event_position;  ///< [m], for increases only
};

/// Receives every update, so that front ends can log them without the core knowing about files.
class UpdateListener {
 public:
  virtual ~UpdateListener() = default;
  virtual void on_update(const Update& update) = 0;
};

}  // namespace groundhog::conditioning
