#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <groundhog/core/config_problem.h>
#include <groundhog/core/input_error.h>
#include <groundhog/render/comparison_chart.h>

#include "canvas.h"

namespace groundhog::render {
namespace {

using detail::Align;
using detail::MarkerShape;
using detail::PlotAxes;
using detail::TextStyle;

// Okabe-Ito's (bar its yellow, too light on white), then a mid grey and a brown: nine models, nine colours.
constexpr std::array<Bgr, 9> kPalette = {detail::kBlue,          detail::kVermillion, detail::kBluishGreen,
                                         detail::kReddishPurple, detail::kOrange,     detail::kSkyBlue,
                                         detail::kBlack,         Bgr{128, 128, 128},  Bgr{10, 81, 140}};
// A second cue beside the colour, for grey print and for the eyes that colours fail.
constexpr std::array<MarkerShape, 6> kShapes = {MarkerShape::kCircle,       MarkerShape::kSquare,
                                                MarkerShape::kTriangleUp,   MarkerShape::kDiamond,
                                                MarkerShape::kTriangleDown, MarkerShape::kCross};

// Layout [px].
constexpr int kTitleBaseline = 32;
constexpr int kPlotTop = 54;         // below the title
constexpr int kMarkerLabelRow = 16;  // a row of day-marker labels above the plot
constexpr int kYTitleCentre = 18;    // the vertical value title's centre column
constexpr int kMinPlotLeft = 72;     // room for the value title and the tick labels
constexpr int kPlotBottom = 62;      // the day tick labels and the day title
constexpr int kMargin = 12;          // at the picture's edges
constexpr int kLegendGap = 20;       // between the plot and the legend
constexpr int kLegendSwatch = 34;    // the sample of line, band and marker
constexpr int kLegendRow = 24;
constexpr int kMinPlotWidth = 160;
constexpr int kMinPlotHeight = 120;
constexpr int kMinDayLabelGap = 40;          // day labels closer than this are thinned out
constexpr double kMinDayPxForMarkers = 9.0;  // closer days get lines only: markers would merge into a band
constexpr double kMarkerRadius = 4.5;
constexpr double kBandOpacity = 0.2;  // light enough that the bands under one another stay in sight
constexpr double kWhiskerLightening = 0.45;
constexpr double kDodgeMax = 12.0;  // lone days' whiskers of two series apart [px], at most
constexpr double kAxisPad = 0.03;   // of the tick range, either side: lines clear of the frame

const TextStyle kTitleStyle{0.7, detail::kText, true};
const TextStyle kAxisTitleStyle{0.5, detail::kText, false};
const TextStyle kTickStyle{0.45, detail::kText, false};
const TextStyle kLegendStyle{0.45, detail::kText, false};
const TextStyle kNoteStyle{0.45, detail::kTextMuted, false};

Bgr colour_of(int colour, std::size_t position) {
  assert(colour >= -1);
  return series_colour(colour < 0 ? static_cast<int>(position) : colour);
}

// A value range as round ticks and the axis a little beyond them.
struct ValueRange {
  double tick_lo = 0.0, tick_hi = 1.0;  // first and last tick
  double step = 0.2;
  double lo = 0.0, hi = 1.0;  // the axis

  void cover(double lo_value, double hi_value) {
    if (!(hi_value > lo_value)) {  // one value, or none: still a range around it
      const double pad = lo_value == 0.0 ? 1.0 : 0.1 * std::abs(lo_value);
      if (lo_value != 0.0) lo_value -= pad;
      hi_value += pad;
    }
    step = detail::nice_step(hi_value - lo_value, 5);
    tick_lo = step * std::floor(lo_value / step + 1e-9);
    tick_hi = step * std::ceil(hi_value / step - 1e-9);
    const double pad = kAxisPad * (tick_hi - tick_lo);
    lo = tick_lo - pad;
    hi = tick_hi + pad;
  }
  // The wider of the end tick labels [px].
  int label_width(const TextStyle& style) const {
    const int decimals = detail::tick_decimals(step);
    return std::max(detail::text_size(fixed_text(tick_lo, decimals), style).width,
                    detail::text_size(fixed_text(tick_hi, decimals), style).width);
  }
};

struct Extent {
  double lo = 0.0, hi = 0.0;
  bool any = false;
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = any ? std::min(lo, v) : v;
    hi = any ? std::max(hi, v) : v;
    any = true;
  }
};

void throw_if_small(const char* what, int width, int height, int plot_width, int plot_height) {
  if (plot_width >= kMinPlotWidth && plot_height >= kMinPlotHeight) return;
  throw InputError(std::string(what) + ": " + std::to_string(width) + " x " + std::to_string(height) +
                   " px is too small; its plot would be " + std::to_string(plot_width) + " x " +
                   std::to_string(plot_height) + " px, and needs at least " + std::to_string(kMinPlotWidth) +
                   " x " + std::to_string(kMinPlotHeight));
}

// Day i's band, when the series has one there.
bool band_at(const BandSeries& s, std::size_t i) {
  if (i >= s.low.size() || i >= s.high.size()) return false;
  if (!std::isfinite(s.low[i]) || !std::isfinite(s.high[i])) return false;
  assert(s.low[i] <= s.high[i] && "a band's low edge is below its high edge");
  return true;
}

// An interval's line from one end to the other [continuous px] along the value axis `axis` (a unit vector),
// a cap across each end but a cut `to`; an interval of no width is its caps alone.
void draw_whisker(cv::Mat& canvas, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                  const Eigen::Vector2d& axis, double cap_half, Bgr colour, bool to_cut = false) {
  const cv::Scalar ink = detail::scalar(colour);
  const auto stroke = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    cv::line(canvas, detail::fixed_point(a), detail::fixed_point(b), ink, 2, cv::LINE_AA, detail::kShift);
  };
  stroke(from, to);
  const Eigen::Vector2d across = Eigen::Vector2d(-axis.y(), axis.x()) * cap_half;
  stroke(from - across, from + across);
  if (!to_cut) stroke(to - across, to + across);
}

// Mixes `colour` into the canvas with the mask's coverage (0..255) times `opacity`, inside `clip`.
void blend(cv::Mat& canvas, const cv::Mat& mask, Bgr colour, double opacity, const cv::Rect& clip) {
  for (int y = clip.y; y < clip.y + clip.height; ++y) {
    for (int x = clip.x; x < clip.x + clip.width; ++x) {
      const double a = opacity * mask.at<std::uint8_t>(y, x) / 255.0;
      if (a <= 0.0) continue;
      auto& px = canvas.at<cv::Vec3b>(y, x);
      const Bgr mixed = detail::mix({px[0], px[1], px[2]}, colour, a);
      px = {mixed.b, mixed.g, mixed.r};
    }
  }
}

// A series' band, cut at `floor`: a tinted polygon over each run of days that have one, a whisker for a day
// alone, `dodge` px aside.
void draw_band(cv::Mat& canvas, const PlotAxes& axes, const BandSeries& s, Bgr colour, double day_px,
               double floor, double dodge) {
  cv::Mat mask = cv::Mat::zeros(canvas.rows, canvas.cols, CV_8U);
  const std::size_t days = s.mean.size();
  bool any = false;
  for (std::size_t first = 0; first < days;) {
    if (!band_at(s, first)) {
      ++first;
      continue;
    }
    std::size_t end = first;
    while (end < days && band_at(s, end)) ++end;
    const auto day = [](std::size_t i) { return static_cast<double>(i + 1); };
    const auto low = [&](std::size_t i) { return std::max(s.low[i], floor); };
    if (end - first == 1) {
      const Eigen::Vector2d aside(dodge, 0.0);
      const Eigen::Vector2d top = axes.at(day(first), std::max(s.high[first], floor)) + aside;
      const Eigen::Vector2d bottom = axes.at(day(first), low(first)) + aside;
      draw_whisker(canvas, top, bottom, {0.0, 1.0}, std::clamp(day_px / 5.0, 2.0, 6.0),
                   detail::mix(colour, detail::kWhite, kWhiskerLightening), s.low[first] < floor);
    } else {
      std::vector<cv::Point> polygon;
      for (std::size_t i = first; i < end; ++i)
        polygon.push_back(detail::fixed_point(axes.at(day(i), std::max(s.high[i], floor))));
      for (std::size_t i = end; i-- > first;) polygon.push_back(detail::fixed_point(axes.at(day(i), low(i))));
      cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{polygon}, cv::Scalar(255), cv::LINE_AA,
                   detail::kShift);
      any = true;
    }
    first = end;
  }
  if (any) blend(canvas, mask, colour, kBandOpacity, axes.plot);
}

// A series' mean: a line through each run of days that have one, and markers where days are wide enough;
// a lone day's marker `dodge` px aside, by its whisker.
void draw_mean(cv::Mat& canvas, const PlotAxes& axes, const BandSeries& s, Bgr colour, MarkerShape shape,
               double day_px, double dodge) {
  std::vector<cv::Point> run;
  const auto flush = [&] {
    if (run.size() > 1)
      cv::polylines(canvas, run, false, detail::scalar(colour), 2, cv::LINE_AA, detail::kShift);
    run.clear();
  };
  for (std::size_t i = 0; i < s.mean.size(); ++i) {
    if (!std::isfinite(s.mean[i])) {
      flush();
      continue;
    }
    run.push_back(detail::fixed_point(axes.at(static_cast<double>(i + 1), s.mean[i])));
  }
  flush();
  // A lone day needs its marker to show at all, however narrow the days.
  const double radius = std::min(kMarkerRadius, std::max(day_px / 3.0, 2.5));
  for (std::size_t i = 0; i < s.mean.size(); ++i) {
    if (!std::isfinite(s.mean[i])) continue;
    const bool alone = (i == 0 || !std::isfinite(s.mean[i - 1])) &&
                       (i + 1 == s.mean.size() || !std::isfinite(s.mean[i + 1]));
    if (day_px < kMinDayPxForMarkers && !alone) continue;
    const Eigen::Vector2d aside(alone ? dodge : 0.0, 0.0);
    detail::draw_marker(canvas, axes.at(static_cast<double>(i + 1), s.mean[i]) + aside, shape, radius, colour,
                        colour);
  }
}

// The text, or as much of it as fits in `max_width` px followed by "...".
std::string fit_text(const std::string& text, const TextStyle& style, int max_width) {
  if (detail::text_size(text, style).width <= max_width) return text;
  std::string cut = text;
  while (!cut.empty() && detail::text_size(cut + "...", style).width > max_width) cut.pop_back();
  return cut + "...";
}

// The title from `x`, or further left and then smaller when it would run off the picture.
void draw_title(cv::Mat& canvas, const std::string& title, int x) {
  TextStyle style = kTitleStyle;
  x = std::min(x, canvas.cols - kMargin - detail::text_size(title, style).width);
  while (x < kMargin && style.scale > 0.4) {
    style.scale -= 0.05;
    x = canvas.cols - kMargin - detail::text_size(title, style).width;
  }
  detail::draw_text(canvas, title, std::max(x, kMargin), kTitleBaseline, style);
}

// A day marker's label above the plot: a flag on its line, the text right of it, or left of it at the
// picture's right edge. Row 0 sits on the plot; the line rises through the rows below its label to it.
struct MarkerLabel {
  double x = 0.0;                  // the line's column
  double left = 0.0, right = 0.0;  // the text's extent
  int row = 0;
};

// Rows for the labels such that no two overlap and no line runs through another's text: from the right, each
// label goes one row above every label already placed that it would meet or whose line it would cover.
void stack_labels(std::vector<MarkerLabel>& labels) {
  std::vector<std::size_t> order(labels.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return labels[a].x > labels[b].x; });
  for (std::size_t k = 0; k < order.size(); ++k) {
    MarkerLabel& label = labels[order[k]];
    for (std::size_t j = 0; j < k; ++j) {
      const MarkerLabel& placed = labels[order[j]];
      const bool meets = placed.left < label.right + 8.0 && label.left < placed.right + 8.0;
      const bool covers = placed.x >= label.left - 4.0 && placed.x <= label.right + 4.0;
      if (meets || covers) label.row = std::max(label.row, placed.row + 1);
    }
  }
}

// The legend's names, cut short past 30 % of the width, and the columns the plot and the legend take.
struct LegendLayout {
  std::vector<std::string> names;
  int legend_width = 0;
  int plot_left = 0;
  int plot_right = 0;
};

template <typename Series>
LegendLayout legend_layout(const std::vector<Series>& series, int width, const ValueRange& range) {
  LegendLayout l;
  int name_width = 0;
  for (const Series& s : series) {
    l.names.push_back(fit_text(s.name, kLegendStyle, width * 3 / 10));
    name_width = std::max(name_width, detail::text_size(l.names.back(), kLegendStyle).width);
  }
  l.legend_width = series.empty() ? 0 : kLegendSwatch + 10 + name_width + 12;
  l.plot_left = std::max(kMinPlotLeft, kYTitleCentre + 14 + range.label_width(kTickStyle) + 12);
  l.plot_right = width - kMargin - (l.legend_width > 0 ? kLegendGap + l.legend_width : 0);
  return l;
}

}  // namespace

Bgr series_colour(int index) {
  assert(index >= 0);
  return kPalette[static_cast<std::size_t>(index) % kPalette.size()];
}

BandChartPicture render_band_chart(const BandChartSpec& spec) {
  std::size_t days = 0;
  Extent values;
  for (const BandSeries& s : spec.series) {
    days = std::max(days, s.mean.size());
    for (std::size_t i = 0; i < s.mean.size(); ++i) {
      values.add(s.mean[i]);
      if (band_at(s, i)) {
        values.add(std::max(s.low[i], spec.y_floor));
        values.add(std::max(s.high[i], spec.y_floor));
      }
    }
  }
  if (spec.y_from_zero || !values.any) values.add(0.0);
  ValueRange range;
  range.cover(values.lo, values.hi);

  const LegendLayout layout = legend_layout(spec.series, spec.width, range);
  const std::vector<std::string>& names = layout.names;
  const int legend_width = layout.legend_width;
  const int plot_left = layout.plot_left;
  const int plot_right = layout.plot_right;

  const double x_lo = 0.5;
  const double x_hi = static_cast<double>(std::max<std::size_t>(days, 1)) + 0.5;
  // Day markers' labels go above the plot, in as many rows as keep them apart.
  std::vector<const DayMarker*> markers;
  std::vector<MarkerLabel> labels;
  const double day_px = (plot_right - plot_left) / (x_hi - x_lo);
  for (const DayMarker& m : spec.markers) {
    if (!(m.day >= x_lo && m.day <= x_hi)) continue;  // outside the days drawn
    markers.push_back(&m);
    MarkerLabel label;
    label.x = plot_left + (m.day - x_lo) * day_px;
    const int width = detail::text_size(m.label, kTickStyle).width;
    const bool flipped = label.x + 4.0 + width > spec.width - kMargin;
    label.left = flipped ? label.x - 4.0 - width : label.x + 4.0;
    label.right = label.left + width;
    labels.push_back(label);
  }
  stack_labels(labels);
  int label_rows = 0;
  for (const MarkerLabel& label : labels) label_rows = std::max(label_rows, label.row + 1);
  const int plot_top = kPlotTop + label_rows * kMarkerLabelRow;
  const cv::Rect plot(plot_left, plot_top, plot_right - plot_left, spec.height - kPlotBottom - plot_top);
  throw_if_small("band chart", spec.width, spec.height, plot.width, plot.height);

  BandChartPicture picture;
  picture.image = Image(spec.width, spec.height, detail::kWhite);
  picture.plot = {plot.x, plot.y, plot.width, plot.height};
  picture.x_lo = x_lo;
  picture.x_hi = x_hi;
  picture.y_lo = range.lo;
  picture.y_hi = range.hi;
  for (std::size_t k = 0; k < spec.series.size(); ++k)
    picture.colours.push_back(colour_of(spec.series[k].colour, k));
  cv::Mat canvas = detail::as_mat(picture.image);
  const PlotAxes axes{plot, x_lo, x_hi, range.lo, range.hi};

  draw_title(canvas, spec.title, plot.x);
  detail::draw_value_ticks(canvas, axes, range.step, kTickStyle);
  // Days: a tick each while they are apart enough to see, a grid line and a label every so many.
  const std::int64_t every = detail::tick_every(day_px, kMinDayLabelGap);
  const int bottom = plot.y + plot.height;
  for (std::size_t d = 1; d <= std::max<std::size_t>(days, 1); ++d) {
    const bool labelled = static_cast<std::int64_t>(d) % every == 0 || every == 1;
    if (!labelled && day_px < 6.0) continue;
    const int x = static_cast<int>(std::lround(axes.at(static_cast<double>(d), 0.0).x() - 0.5));
    cv::line(canvas, {x, bottom}, {x, bottom + (labelled ? 6 : 3)}, detail::scalar(detail::kText), 1,
             cv::LINE_8);
    if (!labelled) continue;
    cv::line(canvas, {x, plot.y}, {x, bottom - 1}, detail::scalar(detail::kGridLine), 1, cv::LINE_8);
    detail::draw_text(canvas, std::to_string(d), x, bottom + 22, kTickStyle, Align::kCenter);
  }
  detail::draw_text(canvas, spec.x_title, plot.x + plot.width / 2, spec.height - 14, kAxisTitleStyle,
                    Align::kCenter);
  detail::draw_vertical_text(canvas, spec.y_title, kYTitleCentre, plot.y + plot.height / 2, kAxisTitleStyle);

  // Lone days' whiskers and markers side by side, centred on their day, within a third of its width.
  const double spacing = std::min(kDodgeMax, day_px / (3.0 * static_cast<double>(spec.series.size())));
  const auto dodge = [&](std::size_t k) {
    return spacing * (static_cast<double>(k) - 0.5 * static_cast<double>(spec.series.size() - 1));
  };
  // Bands under every line, so that no band hides another series' mean.
  for (std::size_t k = 0; k < spec.series.size(); ++k)
    draw_band(canvas, axes, spec.series[k], picture.colours[k], day_px, spec.y_floor, dodge(k));
  const int label_half = detail::text_size("A", kTickStyle).height / 2;
  for (std::size_t k = 0; k < markers.size(); ++k) {
    const MarkerLabel& label = labels[k];
    const int baseline = plot.y - 5 - label.row * kMarkerLabelRow;
    const std::vector<Eigen::Vector2d> line = {{label.x, baseline - label_half + 0.5},
                                               {label.x, bottom - 0.5}};
    detail::draw_dashed_polyline(canvas, line, detail::kTextMuted, 1, 6.0, 4.0);
    detail::draw_text(canvas, markers[k]->label, static_cast<int>(std::lround(label.left)), baseline,
                      kTickStyle);
  }
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    draw_mean(canvas, axes, spec.series[k], picture.colours[k], kShapes[k % kShapes.size()], day_px,
              dodge(k));
  }
  cv::rectangle(canvas, plot, detail::scalar(detail::kFrame), 1, cv::LINE_8);
  if (!values.any || days == 0) {
    detail::draw_text(canvas, "no values to plot", plot.x + plot.width / 2, plot.y + plot.height / 2,
                      kNoteStyle, Align::kCenter);
  }

  // The legend: a sample of each series' band, line and marker, and its name.
  if (!spec.series.empty()) {
    const int x = plot.x + plot.width + kLegendGap;
    picture.legend = {x, plot.y, legend_width, 12 + kLegendRow * static_cast<int>(spec.series.size())};
    const int text_half = detail::text_size("A", kLegendStyle).height / 2;
    for (std::size_t k = 0; k < spec.series.size(); ++k) {
      const BandSeries& s = spec.series[k];
      const Bgr colour = picture.colours[k];
      const int y = plot.y + 6 + kLegendRow * static_cast<int>(k) + kLegendRow / 2;
      bool has_band = false;
      for (std::size_t i = 0; i < s.mean.size() && !has_band; ++i) has_band = band_at(s, i);
      if (has_band) {
        const cv::Rect swatch(x, y - 7, kLegendSwatch, 14);
        cv::Mat mask(canvas.rows, canvas.cols, CV_8U, cv::Scalar(0));
        mask(swatch).setTo(255);
        blend(canvas, mask, colour, kBandOpacity, swatch);
      }
      cv::line(canvas, detail::fixed_point({x + 0.5, y + 0.5}),
               detail::fixed_point({x + kLegendSwatch - 0.5, y + 0.5}), detail::scalar(colour), 2,
               cv::LINE_AA, detail::kShift);
      detail::draw_marker(canvas, {x + kLegendSwatch / 2.0, y + 0.5}, kShapes[k % kShapes.size()],
                          kMarkerRadius, colour, colour);
      detail::draw_text(canvas, names[k], x + kLegendSwatch + 10, y + text_half, kLegendStyle);
    }
  }
  return picture;
}

BarChartPicture render_bar_chart(const BarChartSpec& spec) {
  constexpr int kBarTop = 50;
  constexpr int kBarBottom = 64;  // the value tick labels and the value title
  constexpr int kRowHeight = 44;
  constexpr double kBarThickness = 0.56;  // of a row
  constexpr double kCapHalf = 7.0;
  const int count = static_cast<int>(spec.bars.size());
  const int height = spec.height > 0 ? spec.height : kBarTop + kBarBottom + std::max(count, 3) * kRowHeight;

  Extent values;
  values.add(0.0);  // a bar stands on 0: an axis without it would lie about the lengths
  for (const Bar& bar : spec.bars) {
    values.add(bar.mean);
    if (bar.low && bar.high) {
      values.add(*bar.low);
      values.add(*bar.high);
    }
  }
  ValueRange range;
  range.cover(values.lo, values.hi);

  // Names left of the plot, right-aligned against it; cut short past 40 % of the width.
  std::vector<std::string> names;
  int name_width = 0;
  for (const Bar& bar : spec.bars) {
    std::string name = fit_text(bar.name, kLegendStyle, spec.width * 2 / 5);
    name_width = std::max(name_width, detail::text_size(name, kLegendStyle).width);
    names.push_back(std::move(name));
  }
  // The first and last tick labels stand out half their width past the plot's ends.
  const int half_label = range.label_width(kTickStyle) / 2 + 4;
  const int plot_left = std::max(kMargin + name_width + 14, half_label + 8);
  const cv::Rect plot(plot_left, kBarTop, spec.width - plot_left - std::max(kMargin, half_label),
                      height - kBarTop - kBarBottom);
  throw_if_small("bar chart", spec.width, height, plot.width, plot.height);

  BarChartPicture picture;
  picture.image = Image(spec.width, height, detail::kWhite);
  picture.plot = {plot.x, plot.y, plot.width, plot.height};
  picture.v_lo = range.lo;
  picture.v_hi = range.hi;
  cv::Mat canvas = detail::as_mat(picture.image);
  const PlotAxes axes{plot, range.lo, range.hi, 0.0, 1.0};

  draw_title(canvas, spec.title, kMargin);
  detail::draw_value_ticks(canvas, axes, range.step, kTickStyle, detail::ValueAxis::kX);
  detail::draw_text(canvas, spec.value_title, plot.x + plot.width / 2, height - 14, kAxisTitleStyle,
                    Align::kCenter);

  const double row = static_cast<double>(plot.height) / std::max(count, 1);
  const double zero_x = axes.at(0.0, 0.0).x();
  const int text_half = detail::text_size("A", kLegendStyle).height / 2;
  for (int k = 0; k < count; ++k) {
    const Bar& bar = spec.bars[static_cast<std::size_t>(k)];
    const Bgr colour = colour_of(bar.colour, static_cast<std::size_t>(k));
    picture.colours.push_back(colour);
    const double centre = plot.y + (k + 0.5) * row;
    detail::draw_text(canvas, names[static_cast<std::size_t>(k)], plot.x - 12,
                      static_cast<int>(std::lround(centre)) + text_half, kLegendStyle, Align::kRight);
    if (!std::isfinite(bar.mean)) {
      picture.bars.push_back({});
      detail::draw_text(canvas, "no value", static_cast<int>(std::lround(zero_x)) + 8,
                        static_cast<int>(std::lround(centre)) + text_half, kNoteStyle);
      continue;
    }
    const double end_x = axes.at(bar.mean, 0.0).x();
    const int x0 = static_cast<int>(std::lround(std::min(zero_x, end_x)));
    const int x1 = static_cast<int>(std::lround(std::max(zero_x, end_x)));
    const int half = static_cast<int>(std::lround(kBarThickness * row / 2.0));
    const int y0 = static_cast<int>(std::lround(centre)) - half;
    const cv::Rect rect(x0, y0, std::max(x1 - x0, 1), 2 * half);
    picture.bars.push_back({rect.x, rect.y, rect.width, rect.height});
    cv::rectangle(canvas, rect, detail::scalar(colour), cv::FILLED, cv::LINE_8);
    if (bar.low && bar.high) {
      assert(*bar.low <= *bar.high && "an interval's low end is below its high end");
      draw_whisker(canvas, {axes.at(*bar.low, 0.0).x(), centre}, {axes.at(*bar.high, 0.0).x(), centre},
                   {1.0, 0.0}, kCapHalf, detail::kText);
    }
  }
  // The bars' common foot, over them.
  const int zero_column = static_cast<int>(std::lround(zero_x - 0.5));
  cv::line(canvas, {zero_column, plot.y}, {zero_column, plot.y + plot.height - 1},
           detail::scalar(detail::kText), 1, cv::LINE_8);
  cv::rectangle(canvas, plot, detail::scalar(detail::kFrame), 1, cv::LINE_8);
  if (count == 0) {
    detail::draw_text(canvas, "no values to plot", plot.x + plot.width / 2, plot.y + plot.height / 2,
                      kNoteStyle, Align::kCenter);
  }
  return picture;
}

Image render_trace_chart(const TraceChartSpec& spec) {
  ValueRange range;
  double top = spec.v_max;
  for (const TraceSeries& s : spec.series)
    for (const TracePoint& p : s.points) top = std::max({top, p.v_before, p.v_after});
  range.cover(0.0, top);
  const LegendLayout layout = legend_layout(spec.series, spec.width, range);
  const std::vector<std::string>& names = layout.names;
  const cv::Rect plot(layout.plot_left, kPlotTop, layout.plot_right - layout.plot_left,
                      spec.height - kPlotBottom - kPlotTop);
  throw_if_small("trace chart", spec.width, spec.height, plot.width, plot.height);
  const int days = std::max(1, spec.days);

  Image image(spec.width, spec.height, detail::kWhite);
  cv::Mat canvas = detail::as_mat(image);
  const PlotAxes axes{plot, 0.0, static_cast<double>(days), range.lo, range.hi};
  draw_title(canvas, spec.title, plot.x);
  detail::draw_value_ticks(canvas, axes, range.step, kTickStyle);
  // Each day a column between its boundaries, labelled at its middle while the labels stay apart.
  const double day_px = static_cast<double>(plot.width) / days;
  const std::int64_t every = detail::tick_every(day_px, kMinDayLabelGap);
  const int bottom = plot.y + plot.height;
  for (int d = 0; d <= days; ++d) {
    const int x = static_cast<int>(std::lround(axes.at(d, 0.0).x() - 0.5));
    if (d > 0 && d < days && day_px >= 3.0)
      cv::line(canvas, {x, plot.y}, {x, bottom - 1}, detail::scalar(detail::kGridLine), 1, cv::LINE_8);
    if (d < days && ((d + 1) % every == 0 || every == 1)) {
      const int centre = static_cast<int>(std::lround(axes.at(d + 0.5, 0.0).x()));
      detail::draw_text(canvas, std::to_string(d + 1), centre, bottom + 22, kTickStyle, Align::kCenter);
    }
  }
  detail::draw_text(canvas, "simulated day", plot.x + plot.width / 2, spec.height - 14, kAxisTitleStyle,
                    Align::kCenter);
  detail::draw_vertical_text(canvas, spec.y_title, kYTitleCentre, plot.y + plot.height / 2, kAxisTitleStyle);

  const auto shape_of = [](TracePoint::Kind kind) {
    return kind == TracePoint::Kind::kIncrease   ? MarkerShape::kTriangleUp
           : kind == TracePoint::Kind::kDecrease ? MarkerShape::kTriangleDown
                                                 : MarkerShape::kCross;
  };
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const TraceSeries& s = spec.series[k];
    const Bgr colour = colour_of(-1, k);
    if (s.points.empty()) continue;
    // V holds between updates: a step at each, and on to the run's end after the last.
    double v = s.points.front().v_before;
    std::vector<Eigen::Vector2d> line = {axes.at(s.points.front().day, v)};
    for (const TracePoint& p : s.points) {
      line.push_back(axes.at(p.day, v));
      line.push_back(axes.at(p.day, p.v_after));
      v = p.v_after;
    }
    line.push_back(axes.at(days, v));
    std::vector<cv::Point> fixed;
    for (const Eigen::Vector2d& q : line) fixed.push_back(detail::fixed_point(q));
    cv::polylines(canvas, fixed, false, detail::scalar(colour), 2, cv::LINE_AA, detail::kShift);
    for (const TracePoint& p : s.points)
      detail::draw_marker(canvas, axes.at(p.day, p.v_after), shape_of(p.kind), kMarkerRadius, colour, colour);
  }
  cv::rectangle(canvas, plot, detail::scalar(detail::kFrame), 1, cv::LINE_8);
  bool any = false;
  for (const TraceSeries& s : spec.series) any = any || !s.points.empty();
  if (!any) {
    detail::draw_text(canvas, "no update of this cell", plot.x + plot.width / 2, plot.y + plot.height / 2,
                      kNoteStyle, Align::kCenter);
  }
  if (!spec.series.empty()) {
    const int x = plot.x + plot.width + kLegendGap;
    const int text_half = detail::text_size("A", kLegendStyle).height / 2;
    for (std::size_t k = 0; k < spec.series.size(); ++k) {
      const int y = plot.y + 6 + kLegendRow * static_cast<int>(k) + kLegendRow / 2;
      cv::line(canvas, detail::fixed_point({x + 0.5, y + 0.5}),
               detail::fixed_point({x + kLegendSwatch - 0.5, y + 0.5}), detail::scalar(colour_of(-1, k)), 2,
               cv::LINE_AA, detail::kShift);
      detail::draw_text(canvas, names[k], x + kLegendSwatch + 10, y + text_half, kLegendStyle);
    }
    // What the markers mean, under the legend.
    const int y0 = plot.y + 6 + kLegendRow * static_cast<int>(spec.series.size()) + kLegendRow;
    const std::array<std::pair<MarkerShape, const char*>, 3> keys = {
        {{MarkerShape::kTriangleUp, "increase"},
         {MarkerShape::kTriangleDown, "decrease"},
         {MarkerShape::kCross, "erase"}}};
    for (std::size_t k = 0; k < keys.size(); ++k) {
      const int y = y0 + kLegendRow * static_cast<int>(k);
      detail::draw_marker(canvas, {x + kLegendSwatch / 2.0, y + 0.5}, keys[k].first, kMarkerRadius,
                          detail::kTextMuted, detail::kTextMuted);
      detail::draw_text(canvas, keys[k].second, x + kLegendSwatch + 10, y + text_half, kLegendStyle);
    }
  }
  return image;
}

}  // namespace groundhog::render
