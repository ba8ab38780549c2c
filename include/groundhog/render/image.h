#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace groundhog::render {

/// A colour as 8-bit blue, green and red: OpenCV's channel order, so pixels go to it and back unchanged.
struct Bgr {
  std::uint8_t b = 0;
  std::uint8_t g = 0;
  std::uint8_t r = 0;

  friend bool operator==(const Bgr&, const Bgr&) = default;
};

/// How light a colour looks: Rec. 601 luma, 0 (black) .. 255 (white).
constexpr double luma(Bgr c) { return 0.299 * c.r + 0.587 * c.g + 0.114 * c.b; }

/// A rectangle of pixels: columns x .. x + width - 1, rows y .. y + height - 1, rows counted from the top.
struct PixelRect {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;

  bool contains(int px, int py) const { return px >= x && py >= y && px < x + width && py < y + height; }
  friend bool operator==(const PixelRect&, const PixelRect&) = default;
};

/// An 8-bit BGR picture, rows from the top, three bytes a pixel and no padding. The renderers return it so
/// that users of the library need not see OpenCV.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> bgr;  ///< width * height * 3 bytes

  Image() = default;
  /// A width x height picture filled with one colour.
  Image(int w, int h, Bgr fill);

  bool empty() const { return width == 0 || height == 0; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  /// The pixel in column x, row y (from the top); it must be in the picture.
  Bgr at(int x, int y) const {
    const std::size_t i = offset(x, y);
    return {bgr[i], bgr[i + 1], bgr[i + 2]};
  }
  void set(int x, int y, Bgr c) {
    const std::size_t i = offset(x, y);
    bgr[i] = c.b;
    bgr[i + 1] = c.g;
    bgr[i + 2] = c.r;
  }

  friend bool operator==(const Image&, const Image&) = default;

 private:
  std::size_t offset(int x, int y) const {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
  }
};

}  // namespace groundhog::render
