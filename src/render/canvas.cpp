#include "canvas.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include <groundhog/core/config_problem.h>

namespace groundhog::render::detail {
namespace {

constexpr double kFixedScale = 1 << kShift;

int font_face(const TextStyle& style) {
  return style.bold ? cv::FONT_HERSHEY_DUPLEX : cv::FONT_HERSHEY_SIMPLEX;
}
int font_thickness(const TextStyle& style) { return style.bold && style.scale >= 0.6 ? 2 : 1; }

// The corners of a marker's polygon in fixed point; for the cross, its two strokes' ends; none for a circle.
std::vector<cv::Point> marker_outline(const Eigen::Vector2d& centre, MarkerShape shape, double radius) {
  const auto at = [&](double dx, double dy) { return fixed_point(centre + Eigen::Vector2d(dx, dy)); };
  switch (shape) {
    case MarkerShape::kCircle:
      return {};
    case MarkerShape::kSquare: {
      const double h = 0.85 * radius;  // a square looks bigger than a circle of the same radius
      return {at(-h, -h), at(h, -h), at(h, h), at(-h, h)};
    }
    case MarkerShape::kTriangleUp:
      return {at(0, -1.15 * radius), at(radius, 0.75 * radius), at(-radius, 0.75 * radius)};
    case MarkerShape::kTriangleDown:
      return {at(0, 1.15 * radius), at(radius, -0.75 * radius), at(-radius, -0.75 * radius)};
    case MarkerShape::kDiamond:
      return {at(0, -1.2 * radius), at(radius, 0), at(0, 1.2 * radius), at(-radius, 0)};
    case MarkerShape::kCross: {
      const double h = 0.9 * radius;
      return {at(-h, -h), at(h, h), at(-h, h), at(h, -h)};
    }
  }
  return {};
}

}  // namespace

cv::Mat as_mat(Image& image) { return cv::Mat(image.height, image.width, CV_8UC3, image.bgr.data()); }

cv::Scalar scalar(Bgr c) { return cv::Scalar(c.b, c.g, c.r); }

Bgr mix(Bgr a, Bgr b, double t) {
  const auto channel = [t](std::uint8_t x, std::uint8_t y) {
    return static_cast<std::uint8_t>(std::lround(x + t * (static_cast<double>(y) - x)));
  };
  return {channel(a.b, b.b), channel(a.g, b.g), channel(a.r, b.r)};
}

cv::Point fixed_point(const Eigen::Vector2d& px) {
  return {static_cast<int>(std::lround((px.x() - 0.5) * kFixedScale)),
          static_cast<int>(std::lround((px.y() - 0.5) * kFixedScale))};
}

int fixed_length(double px) { return static_cast<int>(std::lround(px * kFixedScale)); }

cv::Size text_size(const std::string& text, const TextStyle& style) {
  int baseline = 0;
  return cv::getTextSize(text, font_face(style), style.scale, font_thickness(style), &baseline);
}

void draw_text(cv::Mat& canvas, const std::string& text, int x, int y, const TextStyle& style, Align align) {
  const int width = text_size(text, style).width;
  if (align == Align::kCenter) x -= width / 2;
  if (align == Align::kRight) x -= width;
  cv::putText(canvas, text, {x, y}, font_face(style), style.scale, scalar(style.color), font_thickness(style),
              cv::LINE_AA);
}

void draw_hollow_marker(cv::Mat& canvas, const Eigen::Vector2d& centre, MarkerShape shape, double radius,
                        Bgr colour, Bgr halo) {
  const std::vector<cv::Point> polygon = marker_outline(centre, shape, radius);
  for (const auto& [ink, thickness] : {std::pair{halo, 3}, std::pair{colour, 2}}) {
    if (shape == MarkerShape::kCircle) {
      cv::circle(canvas, fixed_point(centre), fixed_length(radius), scalar(ink), thickness, cv::LINE_AA,
                 kShift);
    } else if (shape == MarkerShape::kCross) {
      cv::line(canvas, polygon[0], polygon[1], scalar(ink), thickness, cv::LINE_AA, kShift);
      cv::line(canvas, polygon[2], polygon[3], scalar(ink), thickness, cv::LINE_AA, kShift);
    } else {
      cv::polylines(canvas, polygon, true, scalar(ink), thickness, cv::LINE_AA, kShift);
    }
  }
}

void draw_marker(cv::Mat& canvas, const Eigen::Vector2d& centre, MarkerShape shape, double radius, Bgr fill,
                 Bgr outline, bool filled) {
  if (shape == MarkerShape::kCircle) {
    const cv::Point c = fixed_point(centre);
    if (filled) cv::circle(canvas, c, fixed_length(radius), scalar(fill), cv::FILLED, cv::LINE_AA, kShift);
    cv::circle(canvas, c, fixed_length(radius), scalar(outline), 1, cv::LINE_AA, kShift);
    return;
  }
  const std::vector<cv::Point> polygon = marker_outline(centre, shape, radius);
  if (shape == MarkerShape::kCross) {
    // A thick X: the outline colour drawn wider underneath, the fill on top.
    const int wide = std::max(3, static_cast<int>(std::lround(0.9 * radius)));
    for (const auto& [colour, thickness] : {std::pair{outline, wide + 2}, std::pair{fill, wide}}) {
      cv::line(canvas, polygon[0], polygon[1], scalar(colour), thickness, cv::LINE_AA, kShift);
      cv::line(canvas, polygon[2], polygon[3], scalar(colour), thickness, cv::LINE_AA, kShift);
    }
    return;
  }
  if (filled) cv::fillConvexPoly(canvas, polygon, scalar(fill), cv::LINE_AA, kShift);
  cv::polylines(canvas, polygon, true, scalar(outline), 1, cv::LINE_AA, kShift);
}

void draw_dashed_polyline(cv::Mat& canvas, std::span<const Eigen::Vector2d> points, Bgr color, int thickness,
                          double dash, double gap) {
  const double period = dash + gap;
  double phase = 0.0;  // distance along the pattern at the start of the current segment
  for (std::size_t k = 1; k < points.size(); ++k) {
    const Eigen::Vector2d a = points[k - 1];
    const Eigen::Vector2d d = points[k] - a;
    const double length = d.norm();
    if (length <= 0.0) continue;
    const Eigen::Vector2d u = d / length;
    double s = 0.0;
    while (s < length) {
      const double in_period = std::fmod(phase + s, period);
      const double step = in_period < dash ? dash - in_period : period - in_period;
      const double e = std::min(length, s + step);
      if (in_period < dash) {
        cv::line(canvas, fixed_point(a + s * u), fixed_point(a + e * u), scalar(color), thickness,
                 cv::LINE_AA, kShift);
      }
      s = e;
    }
    phase = std::fmod(phase + length, period);
  }
}

double nice_step(double span, int count) {
  const double raw = span / std::max(1, count);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double fraction = raw / power;
  const double nice = fraction < 1.5 ? 1.0 : fraction < 3.5 ? 2.0 : fraction < 7.5 ? 5.0 : 10.0;
  return nice * power;
}

std::int64_t tick_every(double unit_px, double min_gap) {
  std::int64_t every = 1;
  for (std::int64_t power = 1; static_cast<double>(every) * unit_px < min_gap;) {
    if (every == power) {
      every = 2 * power;
    } else if (every == 2 * power) {
      every = 5 * power;
    } else {
      power *= 10;
      every = power;
    }
  }
  return every;
}

int tick_decimals(double step) { return std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9))); }

void draw_value_ticks(cv::Mat& canvas, const PlotAxes& axes, double step, const TextStyle& style,
                      ValueAxis axis) {
  const cv::Rect& plot = axes.plot;
  const double lo = axis == ValueAxis::kY ? axes.y_lo : axes.x_lo;
  const double hi = axis == ValueAxis::kY ? axes.y_hi : axes.x_hi;
  const int decimals = tick_decimals(step);
  const int label_height = text_size("0", style).height;
  // Multiples of the step, counted rather than summed so that no rounding creeps in.
  const double first = std::ceil(lo / step - 1e-9);
  for (int k = 0; (first + k) * step <= hi + 1e-9 * step; ++k) {
    const double v = (first + k) * step;
    const std::string label = fixed_text(v, decimals);
    if (axis == ValueAxis::kY) {
      const int y = static_cast<int>(std::lround(axes.at(0.0, v).y() - 0.5));
      cv::line(canvas, {plot.x, y}, {plot.x + plot.width - 1, y}, scalar(kGridLine), 1, cv::LINE_8);
      cv::line(canvas, {plot.x - 5, y}, {plot.x, y}, scalar(kText), 1, cv::LINE_8);
      draw_text(canvas, label, plot.x - 9, y + label_height / 2, style, Align::kRight);
    } else {
      const int x = static_cast<int>(std::lround(axes.at(v, 0.0).x() - 0.5));
      const int bottom = plot.y + plot.height;
      cv::line(canvas, {x, plot.y}, {x, bottom - 1}, scalar(kGridLine), 1, cv::LINE_8);
      cv::line(canvas, {x, bottom}, {x, bottom + 5}, scalar(kText), 1, cv::LINE_8);
      draw_text(canvas, label, x, bottom + 10 + label_height, style, Align::kCenter);
    }
  }
}

void draw_vertical_text(cv::Mat& canvas, const std::string& text, int cx, int cy, const TextStyle& style) {
  const cv::Size size = text_size(text, style);
  Image strip(size.width + 4, size.height + 8, kWhite);
  cv::Mat horizontal = as_mat(strip);
  draw_text(horizontal, text, 2, size.height + 2, style);
  cv::Mat vertical;
  cv::rotate(horizontal, vertical, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Rect target(cx - vertical.cols / 2, cy - vertical.rows / 2, vertical.cols, vertical.rows);
  const cv::Rect inside = target & cv::Rect(0, 0, canvas.cols, canvas.rows);
  if (inside.area() <= 0) return;
  vertical(cv::Rect(inside.x - target.x, inside.y - target.y, inside.width, inside.height))
      .copyTo(canvas(inside));
}

}  // namespace groundhog::render::detail
