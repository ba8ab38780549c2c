#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <groundhog/core/config_problem.h>
#include <groundhog/core/input_error.h>
#include <groundhog/render/learning_curve.h>

#include "canvas.h"

namespace groundhog::render {
namespace {

using detail::Align;
using detail::MarkerShape;
using detail::TextStyle;
using Axes = detail::PlotAxes;

// Layout [px].
constexpr int kPlotLeft = 72;         // room for the y tick labels and the y axis labels
constexpr int kPlotTop = 60;          // the title
constexpr int kLegendWidth = 270;     // the legend column right of the panels: "errands done (baseline)"
constexpr int kPlotBottom = 78;       // two lines of x tick labels and the x axis label
constexpr int kPanelGap = 22;         // between panels: the top tick label of one clear of the panel above
constexpr int kMinPanelHeight = 110;  // a legend of two series and their baselines
constexpr int kLegendRow = 24;
constexpr int kMinDayLabelGap = 44;  // x tick labels closer than this are thinned out
constexpr double kMarkerRadius = 4.5;
constexpr double kMinDayPxForMarkers = 9.0;   // closer days get lines only: markers would merge into a band
constexpr double kBaselineLightening = 0.45;  // a baseline colour: this much of the way to white
constexpr double kDash = 9.0;
constexpr double kDashGap = 6.0;

struct Series {
  const char* name;
  int DayRow::*field;
  Bgr colour;
  MarkerShape marker;
};

constexpr std::array<Series, 1> kBumps = {{
    {"bumps", &DayRow::bumps, detail::kVermillion, MarkerShape::kCircle},
}};
constexpr std::array<Series, 1> kDangers = {{
    {"dangers", &DayRow::dangers, detail::kReddishPurple, MarkerShape::kSquare},
}};
constexpr std::array<Series, 2> kErrands = {{
    {"errands done", &DayRow::errands_ok, detail::kBluishGreen, MarkerShape::kTriangleUp},
    {"time-outs", &DayRow::timeouts, detail::kOrange, MarkerShape::kDiamond},
}};

// One panel a kind of count, each with its own scale: a day of 1,600 dangers must not flatten the bumps.
struct PanelSpec {
  const char* name;
  const char* axis_label;
  std::span<const Series> series;
};
const std::array<PanelSpec, 3> kPanels = {{
    {"bumps", "bumps / day", kBumps},
    {"dangers", "dangers / day", kDangers},
    {"errands", "errands / day", kErrands},
}};

const TextStyle kTitleStyle{0.7, detail::kText, true};
const TextStyle kAxisLabelStyle{0.5, detail::kText, false};
const TextStyle kTickStyle{0.45, detail::kText, false};
const TextStyle kWeekdayStyle{0.4, detail::kTextMuted, false};
const TextStyle kLegendStyle{0.45, detail::kText, false};

std::vector<DayRow> sorted(std::span<const DayRow> rows) {
  std::vector<DayRow> out(rows.begin(), rows.end());
  std::stable_sort(out.begin(), out.end(), [](const DayRow& a, const DayRow& b) { return a.day < b.day; });
  return out;
}

void draw_series(cv::Mat& canvas, const Axes& axes, const std::vector<DayRow>& rows, const Series& series,
                 bool baseline) {
  if (rows.empty()) return;
  std::vector<Eigen::Vector2d> points;
  points.reserve(rows.size());
  for (const DayRow& row : rows) points.push_back(axes.at(static_cast<double>(row.day), row.*series.field));
  const Bgr colour =
      baseline ? detail::mix(series.colour, detail::kWhite, kBaselineLightening) : series.colour;
  if (baseline) {
    detail::draw_dashed_polyline(canvas, points, colour, 2, kDash, kDashGap);
  } else {
    std::vector<cv::Point> fixed;
    for (const Eigen::Vector2d& p : points) fixed.push_back(detail::fixed_point(p));
    cv::polylines(canvas, fixed, false, detail::scalar(colour), 2, cv::LINE_AA, detail::kShift);
  }
  const double day_px = axes.plot.width / (axes.x_hi - axes.x_lo);
  if (day_px < kMinDayPxForMarkers) return;
  const double radius = std::min(kMarkerRadius, day_px / 3.0);
  for (const Eigen::Vector2d& p : points) {
    detail::draw_marker(canvas, p, series.marker, radius, baseline ? detail::kWhite : colour, colour);
  }
}

void draw_legend_entry(cv::Mat& canvas, int x, int y, const Series& series, bool baseline) {
  const Bgr colour =
      baseline ? detail::mix(series.colour, detail::kWhite, kBaselineLightening) : series.colour;
  const std::vector<Eigen::Vector2d> line = {{x + 0.5, y + 0.5}, {x + 34.5, y + 0.5}};
  if (baseline) {
    detail::draw_dashed_polyline(canvas, line, colour, 2, kDash, kDashGap);
  } else {
    cv::line(canvas, detail::fixed_point(line[0]), detail::fixed_point(line[1]), detail::scalar(colour), 2,
             cv::LINE_AA, detail::kShift);
  }
  detail::draw_marker(canvas, {x + 17.5, y + 0.5}, series.marker, kMarkerRadius,
                      baseline ? detail::kWhite : colour, colour);
  const std::string label = std::string(series.name) + (baseline ? " (baseline)" : "");
  detail::draw_text(canvas, label, x + 44, y + detail::text_size("A", kLegendStyle).height / 2, kLegendStyle);
}

}  // namespace

LearningCurvePicture render_learning_curve(std::span<const DayRow> days, std::span<const DayRow> baseline,
                                           const LearningCurveStyle& style) {
  const int panels = static_cast<int>(kPanels.size());
  const int min_width = kPlotLeft + kLegendWidth + 100;
  const int min_height = kPlotTop + kPlotBottom + panels * kMinPanelHeight + (panels - 1) * kPanelGap;
  if (style.width < min_width || style.height < min_height) {
    throw InputError("learning curve: " + std::to_string(style.width) + " x " + std::to_string(style.height) +
                     " px is too small; it needs at least " + std::to_string(min_width) + " x " +
                     std::to_string(min_height) + " px");
  }
  const std::vector<DayRow> run = sorted(days);
  const std::vector<DayRow> base = sorted(baseline);

  // The x range: every day of both runs, half a day of room either side; one day still gives a range.
  std::int64_t first = 0;
  std::int64_t last = 0;
  bool any = false;
  for (const std::vector<DayRow>* rows : {&run, &base}) {
    for (const DayRow& row : *rows) {
      first = any ? std::min(first, row.day) : row.day;
      last = any ? std::max(last, row.day) : row.day;
      any = true;
    }
  }

  LearningCurvePicture picture;
  picture.image = Image(style.width, style.height, detail::kWhite);
  cv::Mat canvas = detail::as_mat(picture.image);
  detail::draw_text(canvas, style.title, kPlotLeft, 34, kTitleStyle);

  const int plot_width = style.width - kPlotLeft - kLegendWidth;
  const int panel_height = (style.height - kPlotTop - kPlotBottom - (panels - 1) * kPanelGap) / panels;
  const double x_lo = static_cast<double>(first) - 0.5;
  const double x_hi = static_cast<double>(last) + 0.5;
  // x ticks: one a day, thinned to every 2nd, 5th, 10th ... day when they would crowd.
  const double day_px = plot_width / (x_hi - x_lo);
  const std::int64_t every = detail::tick_every(day_px, kMinDayLabelGap);
  const auto labelled = [every](std::int64_t d) { return every == 1 || (d + 1) % every == 0; };

  for (int k = 0; k < panels; ++k) {
    const PanelSpec& spec = kPanels[static_cast<std::size_t>(k)];
    const cv::Rect plot(kPlotLeft, kPlotTop + k * (panel_height + kPanelGap), plot_width, panel_height);

    // The y range: whole counts from 0, at least 0..5 so that all zeros still draw a proper axis, with
    // room above the highest point of either run.
    int highest = 0;
    for (const std::vector<DayRow>* rows : {&run, &base}) {
      for (const DayRow& row : *rows) {
        for (const Series& series : spec.series) highest = std::max(highest, row.*series.field);
      }
    }
    const double top_value = std::max(highest, 4);
    const double step = std::max(1.0, detail::nice_step(top_value, 4));
    const double y_hi = step * std::ceil((top_value + 0.5 * step) / step);
    const Axes axes{plot, x_lo, x_hi, -0.04 * y_hi, y_hi};
    picture.panels.push_back({spec.name, {plot.x, plot.y, plot.width, plot.height}, axes.y_lo, axes.y_hi});

    // Grid lines: a row a y tick, a column a labelled day, so the panels read across one another.
    detail::draw_value_ticks(canvas, axes, step, kTickStyle);
    for (std::int64_t d = first; any && d <= last; ++d) {
      const int x = static_cast<int>(std::lround(axes.at(static_cast<double>(d), 0.0).x() - 0.5));
      const int y = plot.y + plot.height;
      if (labelled(d)) {
        cv::line(canvas, {x, plot.y}, {x, y - 1}, detail::scalar(detail::kGridLine), 1, cv::LINE_8);
      }
      cv::line(canvas, {x, y}, {x, y + (labelled(d) ? 7 : 4)}, detail::scalar(detail::kText), 1, cv::LINE_8);
    }
    cv::rectangle(canvas, plot, detail::scalar(detail::kFrame), 1, cv::LINE_8);
    detail::draw_vertical_text(canvas, spec.axis_label, 18, plot.y + plot.height / 2, kAxisLabelStyle);
    if (!any) {
      detail::draw_text(canvas, "no days to plot", plot.x + plot.width / 2, plot.y + plot.height / 2,
                        kAxisLabelStyle, Align::kCenter);
    }

    // Baseline first, so the run itself lies on top.
    for (const Series& series : spec.series) draw_series(canvas, axes, base, series, true);
    for (const Series& series : spec.series) draw_series(canvas, axes, run, series, false);

    const int legend_x = plot.x + plot.width + 24;
    int legend_y = plot.y + 14;
    for (const Series& series : spec.series) {
      draw_legend_entry(canvas, legend_x, legend_y, series, false);
      legend_y += kLegendRow;
    }
    if (!base.empty()) {
      legend_y += 8;
      for (const Series& series : spec.series) {
        draw_legend_entry(canvas, legend_x, legend_y, series, true);
        legend_y += kLegendRow;
      }
    }
  }

  // The day axis, under the last panel: each day's number and weekday.
  const PixelRect& bottom = picture.panels.back().plot;
  const Axes day_axis{{bottom.x, bottom.y, bottom.width, bottom.height}, x_lo, x_hi, 0.0, 1.0};
  for (std::int64_t d = first; any && d <= last; ++d) {
    if (!labelled(d)) continue;
    const int x = static_cast<int>(std::lround(day_axis.at(static_cast<double>(d), 0.0).x() - 0.5));
    const int y = bottom.y + bottom.height;
    detail::draw_text(canvas, std::to_string(d + 1), x, y + 22, kTickStyle, Align::kCenter);
    // The weekday under the day: from the run's row for that day, else the baseline's.
    for (const std::vector<DayRow>* rows : {&run, &base}) {
      const auto it = std::find_if(rows->begin(), rows->end(), [d](const DayRow& r) { return r.day == d; });
      if (it == rows->end()) continue;
      detail::draw_text(canvas, std::string(weekday_name(it->weekday)), x, y + 38, kWeekdayStyle,
                        Align::kCenter);
      break;
    }
  }
  detail::draw_text(canvas, "day (weekday)", bottom.x + bottom.width / 2, style.height - 12, kAxisLabelStyle,
                    Align::kCenter);
  return picture;
}

}  // namespace groundhog::render
