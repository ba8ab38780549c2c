#include <cstdio>

#include <groundhog/conditioning/cost_map.h>

namespace groundhog::conditioning {

std::string hours_text(int hour) {
  char text[32];
  std::snprintf(text, sizeof text, "%02d:00-%02d:00", hour, hour + 1);
  return text;
}

std::string hours_text(int hour, std::optional<Weekday> weekday) {
  if (!weekday) return hours_text(hour) + ", every weekday";
  return std::string(weekday_name(*weekday)) + " " + hours_text(hour);
}

}  // namespace groundhog::conditioning
