#pragma once

// Drawing helpers shared by the renderers; private to the render module, so OpenCV stays out of the public
// headers.

#include <cstdint>
#include <span>
#include <string>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <groundhog/render/image.h>

namespace groundhog::render::detail {

inline constexpr Bgr kWhite{255, 255, 255};
inline constexpr Bgr kBlack{0, 0, 0};
inline constexpr Bgr kText{30, 30, 30};         // near-black: body text
inline constexpr Bgr kTextMuted{90, 90, 90};    // second lines, notes
inline constexpr Bgr kFrame{150, 150, 150};     // plot frames
inline constexpr Bgr kGridLine{210, 210, 210};  // light grey, visible on white and over colours

// Okabe-Ito colours, which colour-blind eyes tell apart.
inline constexpr Bgr kBlue{178, 114, 0};
inline constexpr Bgr kVermillion{0, 94, 213};
inline constexpr Bgr kBluishGreen{115, 158, 0};
inline constexpr Bgr kReddishPurple{167, 121, 204};
inline constexpr Bgr kOrange{0, 159, 230};
inline constexpr Bgr kSkyBlue{233, 180, 86};

/// A view of the picture's pixels as an OpenCV matrix, sharing them (no copy).
cv::Mat as_mat(Image& image);
cv::Scalar scalar(Bgr c);
/// a + t (b - a), per channel.
Bgr mix(Bgr a, Bgr b, double t);

/// Fractional bits of the coordinates given to OpenCV's drawing functions, for smooth anti-aliased shapes.
inline constexpr int kShift = 4;
/// Continuous pixel coordinates (pixel i spans [i, i + 1)) as an OpenCV fixed-point point, whose integer
/// positions are pixel centres.
cv::Point fixed_point(const Eigen::Vector2d& px);
/// A length [px] in the same fixed point.
int fixed_length(double px);

/// Text in a Hershey font.
struct TextStyle {
  double scale = 0.5;  ///< Hershey scale: 0.5 gives capitals about 11 px tall
  Bgr color = kText;
  bool bold = false;  ///< the duplex face, drawn thicker
};
enum class Align { kLeft, kCenter, kRight };

/// Width and height above the baseline [px] of a text.
cv::Size text_size(const std::string& text, const TextStyle& style);
/// Draws a text with its baseline at y; x is its left end, centre or right end as `align` says.
void draw_text(cv::Mat& canvas, const std::string& text, int x, int y, const TextStyle& style,
               Align align = Align::kLeft);

enum class MarkerShape { kCircle, kSquare, kTriangleUp, kTriangleDown, kDiamond, kCross };
/// A marker of about `radius` px around a centre in continuous pixel coordinates, filled (or hollow) and
/// outlined.
void draw_marker(cv::Mat& canvas, const Eigen::Vector2d& centre, MarkerShape shape, double radius, Bgr fill,
                 Bgr outline, bool filled = true);

/// The outline of a marker of about `radius` px around a centre in continuous pixel coordinates: a stroke
/// of `colour` on a thin `halo`, so that it shows on light and dark ground alike and what is under its middle
/// stays in sight.
void draw_hollow_marker(cv::Mat& canvas, const Eigen::Vector2d& centre, MarkerShape shape, double radius,
                        Bgr colour, Bgr halo);

/// A polyline [continuous px] of dashes `dash` px long with `gap` px between them, the pattern carried on
/// across vertices.
void draw_dashed_polyline(cv::Mat& canvas, std::span<const Eigen::Vector2d> points, Bgr color, int thickness,
                          double dash, double gap);

/// A round step (1, 2 or 5 times a power of ten) that cuts `span` > 0 into about `count` pieces.
double nice_step(double span, int count);

/// How many units apart labelled ticks go, 1, 2, 5, 10, 20, 50 ..., so that labels `unit_px` px a unit
/// apart are at least `min_gap` px apart.
std::int64_t tick_every(double unit_px, double min_gap);

/// Maps data (x to the right, y up) to continuous pixel coordinates of a plot rectangle.
struct PlotAxes {
  cv::Rect plot;
  double x_lo, x_hi;
  double y_lo, y_hi;

  Eigen::Vector2d at(double x, double y) const {
    return {plot.x + (x - x_lo) / (x_hi - x_lo) * plot.width,
            plot.y + plot.height - (y - y_lo) / (y_hi - y_lo) * plot.height};
  }
};

/// Decimals that a tick label at multiples of `step` needs: 0 for whole steps, 1 for 0.5 and 0.2, and so on.
int tick_decimals(double step);

/// Which of a plot's axes carries the values that draw_value_ticks marks.
enum class ValueAxis { kY, kX };

/// A grid line, a tick and a label at every multiple of `step` in the axis's range: along y, rows labelled
/// on the left; along x, columns labelled below. Labels carry as many decimals as the step needs.
void draw_value_ticks(cv::Mat& canvas, const PlotAxes& axes, double step, const TextStyle& style,
                      ValueAxis axis = ValueAxis::kY);

/// Text turned a quarter left (reading upwards), its centre at (cx, cy).
void draw_vertical_text(cv::Mat& canvas, const std::string& text, int cx, int cy, const TextStyle& style);

}  // namespace groundhog::render::detail
