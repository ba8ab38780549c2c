#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace groundhog::render {

/// Maps world coordinates [m] to the pixel coordinates of a picture and back. Pixel x grows to the right like
/// world x; pixel y grows downwards, against world y. Pixel coordinates are continuous: pixel (i, j) (column
/// i, row j from the top) covers [i, i + 1) x [j, j + 1), so its centre is at (i + 0.5, j + 0.5).
class ViewTransform {
 public:
  ViewTransform() = default;
  /// Draws the world rectangle `view` [m] at `pixels_per_metre` [px/m] > 0, with its top-left corner
  /// (view.min().x(), view.max().y()) at pixel coordinates `top_left` [px].
  ViewTransform(const Eigen::AlignedBox2d& view, double pixels_per_metre,
                const Eigen::Vector2d& top_left = Eigen::Vector2d::Zero());

  /// Continuous pixel coordinates [px] of a world point [m].
  Eigen::Vector2d to_pixel(const Eigen::Vector2d& p_W) const;
  /// The pixel (column, row) a world point [m] falls in; it may lie outside the picture.
  Eigen::Vector2i pixel_of(const Eigen::Vector2d& p_W) const;
  /// The world point [m] at continuous pixel coordinates [px].
  Eigen::Vector2d to_world(const Eigen::Vector2d& pixel) const;

  /// The world rectangle drawn [m].
  const Eigen::AlignedBox2d& view() const { return view_; }
  /// Scale [px/m].
  double pixels_per_metre() const { return pixels_per_metre_; }
  /// Where the view's top-left corner lands [px].
  const Eigen::Vector2d& top_left() const { return top_left_; }
  /// The same mapping with the view's top-left corner moved to `top_left` [px].
  ViewTransform moved_to(const Eigen::Vector2d& top_left) const {
    return ViewTransform(view_, pixels_per_metre_, top_left);
  }

 private:
  Eigen::AlignedBox2d view_{Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones()};
  double pixels_per_metre_ = 1.0;
  Eigen::Vector2d top_left_ = Eigen::Vector2d::Zero();
};

}  // namespace groundhog::render
