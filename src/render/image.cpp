#include <cassert>

#include <groundhog/render/image.h>

namespace groundhog::render {

Image::Image(int w, int h, Bgr fill) : width(w), height(h) {
  assert(w >= 0 && h >= 0);
  bgr.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
  for (std::size_t i = 0; i < bgr.size(); i += 3) {
    bgr[i] = fill.b;
    bgr[i + 1] = fill.g;
    bgr[i + 2] = fill.r;
  }
}

}  // namespace groundhog::render
