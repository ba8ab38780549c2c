#include <groundhog/conditioning/event.h>

namespace groundhog::conditioning {
namespace {

constexpr std::array<std::string_view, kEventTypeCount> kNames = {"hit_left", "hit_front",  "hit_right",
                                                                  "approach", "approached", "danger"};
constexpr std::array<std::string_view, kEventTypeCount> kSentences = {
    "I hit something on the left", "I hit something in front of me", "I hit something on the right",
    "I approach something",        "something approaches me",        "I am in danger"};

}  // namespace

std::string_view event_name(EventType type) { return kNames[index_of(type)]; }

std::string_view event_sentence(EventType type) { return kSentences[index_of(type)]; }

std::optional<EventType> parse_event_name(std::string_view name) {
  for (EventType type : kAllEventTypes) {
    if (kNames[index_of(type)] == name) return type;
  }
  return std::nullopt;
}

}  // namespace groundhog::conditioning
