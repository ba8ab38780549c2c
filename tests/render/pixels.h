#pragma once

// Pixel probes shared by the render tests.

#include <algorithm>
#include <cstdlib>

#include <groundhog/render/image.h>

namespace groundhog::render::pixel_probe {

/// The largest difference of two colours in any channel.
inline int channel_distance(Bgr a, Bgr b) {
  return std::max({std::abs(a.b - b.b), std::abs(a.g - b.g), std::abs(a.r - b.r)});
}

/// Pixels of a rectangle whose colour is within `tolerance` of `colour`.
inline int count_in(const Image& image, const PixelRect& rect, Bgr colour, int tolerance = 10) {
  int count = 0;
  for (int y = rect.y; y < rect.y + rect.height; ++y) {
    for (int x = rect.x; x < rect.x + rect.width; ++x)
      count += channel_distance(image.at(x, y), colour) <= tolerance;
  }
  return count;
}

/// Pixels of the whole picture whose colour is within `tolerance` of `colour`.
inline int count_near(const Image& image, Bgr colour, int tolerance) {
  return count_in(image, {0, 0, image.width, image.height}, colour, tolerance);
}

}  // namespace groundhog::render::pixel_probe
