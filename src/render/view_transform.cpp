#include <cassert>
#include <cmath>

#include <groundhog/render/view_transform.h>

namespace groundhog::render {

ViewTransform::ViewTransform(const Eigen::AlignedBox2d& view, double pixels_per_metre,
                             const Eigen::Vector2d& top_left)
    : view_(view), pixels_per_metre_(pixels_per_metre), top_left_(top_left) {
  assert(pixels_per_metre > 0.0 && !view.isEmpty());
}

Eigen::Vector2d ViewTransform::to_pixel(const Eigen::Vector2d& p_W) const {
  return top_left_ +
         pixels_per_metre_ * Eigen::Vector2d(p_W.x() - view_.min().x(), view_.max().y() - p_W.y());
}

Eigen::Vector2i ViewTransform::pixel_of(const Eigen::Vector2d& p_W) const {
  const Eigen::Vector2d px = to_pixel(p_W);
  return {static_cast<int>(std::floor(px.x())), static_cast<int>(std::floor(px.y()))};
}

Eigen::Vector2d ViewTransform::to_world(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d d = (pixel - top_left_) / pixels_per_metre_;
  return {view_.min().x() + d.x(), view_.max().y() - d.y()};
}

}  // namespace groundhog::render
