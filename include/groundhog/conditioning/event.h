#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include <groundhog/core/pose2.h>
#include <groundhog/core/week_time.h>

namespace groundhog::conditioning {

/// The interpreter unit's sentences: the unconditioned stimuli of the thesis (4.1).
enum class EventType : std::uint8_t {
  kHitLeft,     ///< "I hit something on the left"
  kHitFront,    ///< "I hit something in front of me"
  kHitRight,    ///< "I hit something on the right"
  kApproach,    ///< "I approach something"
  kApproached,  ///< "something approaches me"
  kDanger,      ///< "I am in danger" (wheel drop)
};

inline constexpr int kEventTypeCount = 6;
inline constexpr std::array<EventType, kEventTypeCount> kAllEventTypes = {
    EventType::kHitLeft,  EventType::kHitFront,   EventType::kHitRight,
    EventType::kApproach, EventType::kApproached, EventType::kDanger};

/// The event's name in files: hit_left, hit_front, hit_right, approach, approached, danger.
std::string_view event_name(EventType type);
/// The thesis's sentence for the event.
std::string_view event_sentence(EventType type);
std::optional<EventType> parse_event_name(std::string_view name);

constexpr int index_of(EventType type) { return static_cast<int>(type); }

/// One event as the interpreter raised it: what, where the robot was, and when.
struct Event {
  EventType type = EventType::kHitFront;
  Pose2 robot;  ///< the robot's pose when the event was sensed (world frame)
  WeekTime time;
};

}  // namespace groundhog::conditioning
