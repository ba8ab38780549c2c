#include <algorithm>
#include <array>
#include <cmath>

#include <groundhog/render/color_map.h>

namespace groundhog::render {
namespace {

struct Rgb {
  double r, g, b;
};

// Viridis's 16 published anchors, evenly spaced from t = 0 to t = 1 (#440154, #481A6C, ... #FDE725).
constexpr std::array<Rgb, 16> kViridisAnchors = {{
    {68, 1, 84},     // #440154
    {72, 26, 108},   // #481A6C
    {71, 47, 125},   // #472F7D
    {65, 68, 135},   // #414487
    {57, 86, 140},   // #39568C
    {49, 104, 142},  // #31688E
    {42, 120, 142},  // #2A788E
    {35, 136, 142},  // #23888E
    {31, 152, 139},  // #1F988B
    {34, 168, 132},  // #22A884
    {53, 183, 121},  // #35B779
    {84, 197, 104},  // #54C568
    {122, 209, 81},  // #7AD151
    {165, 219, 54},  // #A5DB36
    {210, 226, 27},  // #D2E21B
    {253, 231, 37},  // #FDE725
}};

std::uint8_t to_byte(double value) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(value, 0.0, 255.0)));
}

}  // namespace

Bgr viridis(double t) {
  if (!(t > 0.0)) t = 0.0;  // also NaN
  t = std::min(t, 1.0);
  const double position = t * static_cast<double>(kViridisAnchors.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(position), kViridisAnchors.size() - 2);
  const double f = position - static_cast<double>(i);
  const Rgb& a = kViridisAnchors[i];
  const Rgb& b = kViridisAnchors[i + 1];
  return {to_byte(a.b + f * (b.b - a.b)), to_byte(a.g + f * (b.g - a.g)), to_byte(a.r + f * (b.r - a.r))};
}

Bgr v_color(double v, double v_max) { return viridis(v / v_max); }

}  // namespace groundhog::render
