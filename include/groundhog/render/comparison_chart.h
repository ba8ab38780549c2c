#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <groundhog/render/image.h>

namespace groundhog::render {

/// The colour of series `index` in the comparison charts: the Okabe-Ito colours, which colour-blind eyes tell
/// apart, in a fixed order (blue, vermillion, bluish green, reddish purple, orange, sky blue, black), then a
/// mid grey and a brown, then round again. The band and bar charts use the same, so a model keeps its colour
/// across figures.
Bgr series_colour(int index);

/// One model's mean per day with a confidence band around it.
struct BandSeries {
  std::string name;          ///< in the legend
  std::vector<double> mean;  ///< mean[i] is day i + 1's; NaN: no point that day (the line breaks there)
  std::vector<double> low;   ///< the band's lower edge per day; empty, shorter, or NaN: no band that day
  std::vector<double> high;  ///< its upper edge per day, likewise
  int colour = -1;           ///< index into series_colour; -1: the series' position
};

/// A vertical line across the plot at a day, labelled above the plot: "schedule changes". One outside the
/// days drawn (0.5 .. D + 0.5) is left out.
struct DayMarker {
  double day = 0.0;  ///< on the day axis: 8 is day 8's column, 7.5 between days 7 and 8
  std::string label;
};

struct BandChartSpec {
  std::string title;
  std::string x_title = "day";
  std::string y_title;
  std::vector<BandSeries> series;
  std::vector<DayMarker> markers;
  bool y_from_zero = true;  ///< the value axis reaches 0 (counts, rates); false: it fits the data alone
  /// The least value the quantity can take (0 for counts): a band reaching below it is cut there, a whisker
  /// without its cap at the cut end, and the axis goes no lower.
  double y_floor = -std::numeric_limits<double>::infinity();
  int width = 960;   ///< [px]
  int height = 540;  ///< [px]
};

/// A rendered band chart and where things are in it, so that tests and tools can probe pixels.
struct BandChartPicture {
  Image image;
  PixelRect plot;                 ///< the framed plot area
  PixelRect legend;               ///< the legend's box, right of the plot
  double x_lo = 0.0, x_hi = 1.0;  ///< [day] at the plot's left and right edges
  double y_lo = 0.0, y_hi = 1.0;  ///< [value] at its bottom and top edges
  std::vector<Bgr> colours;       ///< each series' colour, in the spec's order

  /// Continuous pixel coordinates (pixel i spans [i, i + 1)) of a day and of a value.
  double x_of(double day) const { return plot.x + (day - x_lo) / (x_hi - x_lo) * plot.width; }
  double y_of(double value) const {
    return plot.y + plot.height - (value - y_lo) / (y_hi - y_lo) * plot.height;
  }
};

/// Days 1..D (D the longest series) across, a value up: each series a mean line with markers over its
/// confidence band, a light tint of its colour that shows overlapping bands through one another; a day whose
/// band stands alone (its neighbours have none) gets a whisker instead. Day markers are dashed vertical
/// lines. Where two or more series have a lone day, their whiskers and markers there stand side by side, a
/// few pixels apart, so that none hides another. A legend right of the plot names each series. Throws
/// InputError when the size is too small for a plot.
BandChartPicture render_band_chart(const BandChartSpec& spec);

/// One bar: a model's mean with its confidence interval.
struct Bar {
  std::string name;  ///< beside the bar
  double mean = 0.0;
  std::optional<double> low;  ///< the interval's ends; without both, no whisker
  std::optional<double> high;
  int colour = -1;  ///< index into series_colour; -1: the bar's position
};

struct BarChartSpec {
  std::string title;
  std::string value_title;  ///< the value axis's title: "bumps / day"
  std::vector<Bar> bars;
  int width = 720;  ///< [px]
  int height = 0;   ///< [px]; 0: enough for the bars, 44 px each
};

/// A rendered bar chart and where things are in it.
struct BarChartPicture {
  Image image;
  PixelRect plot;
  double v_lo = 0.0, v_hi = 1.0;  ///< [value] at the plot's left and right edges
  std::vector<PixelRect> bars;    ///< each bar's rectangle, in the spec's order
  std::vector<Bgr> colours;

  /// Continuous pixel column of a value.
  double x_of(double value) const { return plot.x + (value - v_lo) / (v_hi - v_lo) * plot.width; }
};

/// Horizontal bars, one a row, top to bottom in the spec's order, from 0 to each mean, with whiskers from
/// low to high; names on the left, where long ones fit; the value axis along the bottom, always through 0.
/// Throws InputError when the size is too small.
BarChartPicture render_bar_chart(const BarChartSpec& spec);

/// One change of V in a trace: when, what V became, and which way.
struct TracePoint {
  double day = 0.0;  ///< [day] since the run's first midnight: 1.5 is day 2 at noon
  double v_before = 0.0;
  double v_after = 0.0;
  enum class Kind { kIncrease, kDecrease, kErase } kind = Kind::kIncrease;
};

/// One layer's (or cue's) V of a cell over time.
struct TraceSeries {
  std::string name;                ///< in the legend: "12:00-13:00"
  std::vector<TracePoint> points;  ///< in time order
};

struct TraceChartSpec {
  std::string title;
  std::string y_title = "V";
  std::vector<TraceSeries> series;
  int days = 1;          ///< the run's days: the x axis spans 0 .. days, a boundary line between days
  double v_max = 100.0;  ///< the value axis reaches at least this
  int width = 960;       ///< [px]
  int height = 480;      ///< [px]
};

/// V after every update of one cell, a line per series that holds between updates (steps), increases marked
/// with an upward triangle, decreases with a downward one, erases with a cross; the days' boundaries are
/// vertical lines, each day labelled. Throws InputError when the size is too small for a plot.
Image render_trace_chart(const TraceChartSpec& spec);

}  // namespace groundhog::render
