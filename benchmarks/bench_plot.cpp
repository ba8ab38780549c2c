// Draws columns of a CSV file as a line plot (PNG), for the scaling figures in docs/benchmarks/.
//
// bench_plot --csv FILE --out FILE.png --x COLUMN --series COLUMN=LABEL[;COLUMN=LABEL...]
//            [--title TEXT] [--xlabel TEXT] [--ylabel TEXT] [--logx] [--logy] [--hline VALUE=LABEL] [--fit]
//
// --hline draws a dashed horizontal line (a goal, a budget); --fit draws the least-squares line through the
// first series, with its equation in the legend.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "line_fit.h"

namespace {

constexpr int kWidth = 960;
constexpr int kHeight = 600;
constexpr int kLeft = 100;
constexpr int kRight = 30;
constexpr int kTop = 60;
constexpr int kBottom = 75;
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kTickScale = 0.5;
constexpr double kLabelScale = 0.6;
constexpr double kTitleScale = 0.75;

const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kGrid(225, 225, 225);
const cv::Scalar kGoal(40, 40, 200);
const cv::Scalar kFitColor(120, 120, 120);
// Blue, orange, green, purple, brown, grey, pink (BGR); red is the goal line's.
const std::vector<cv::Scalar> kColors = {{180, 119, 31}, {14, 127, 255}, {44, 160, 44},  {189, 103, 148},
                                         {75, 86, 140},  {90, 90, 90},   {194, 119, 227}};

struct Series {
  std::string column;
  std::string label;
  std::vector<double> y;
};

struct Options {
  std::string csv, out, x, title, xlabel, ylabel;
  std::vector<Series> series;
  bool logx = false, logy = false, fit = false;
  bool has_hline = false;
  double hline = 0.0;
  std::string hline_label;
};

[[noreturn]] void fail(const std::string& message) {
  std::fprintf(stderr, "bench_plot: %s\n", message.c_str());
  std::exit(2);
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, separator)) parts.push_back(part);
  return parts;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) fail("missing value after " + a);
      return argv[++i];
    };
    if (a == "--csv") {
      o.csv = value();
    } else if (a == "--out") {
      o.out = value();
    } else if (a == "--x") {
      o.x = value();
    } else if (a == "--series") {
      for (const std::string& s : split(value(), ';')) {
        const std::size_t eq = s.find('=');
        o.series.push_back({s.substr(0, eq), eq == std::string::npos ? s : s.substr(eq + 1), {}});
      }
    } else if (a == "--title") {
      o.title = value();
    } else if (a == "--xlabel") {
      o.xlabel = value();
    } else if (a == "--ylabel") {
      o.ylabel = value();
    } else if (a == "--logx") {
      o.logx = true;
    } else if (a == "--logy") {
      o.logy = true;
    } else if (a == "--fit") {
      o.fit = true;
    } else if (a == "--hline") {
      const std::string v = value();
      const std::size_t eq = v.find('=');
      o.has_hline = true;
      o.hline = std::atof(v.substr(0, eq).c_str());
      o.hline_label = eq == std::string::npos ? "" : v.substr(eq + 1);
    } else {
      fail("unknown option " + a);
    }
  }
  if (o.csv.empty() || o.out.empty() || o.x.empty() || o.series.empty())
    fail("usage: bench_plot --csv FILE --out FILE.png --x COLUMN --series COLUMN=LABEL[;...] [options]");
  return o;
}

// The CSV's columns by name.
std::map<std::string, std::vector<double>> read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail("cannot read " + path);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> names = split(line, ',');
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line, ',');
    for (std::size_t i = 0; i < names.size() && i < cells.size(); ++i)
      columns[names[i]].push_back(std::atof(cells[i].c_str()));
  }
  return columns;
}

// An axis: data range to pixels, linear or logarithmic, and its ticks.
struct Axis {
  double lo = 0.0, hi = 1.0;
  bool log = false;
  double to_unit(double v) const {
    if (log) return (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
    return (v - lo) / (hi - lo);
  }
  std::vector<double> ticks() const {
    std::vector<double> t;
    if (log) {
      const int first = static_cast<int>(std::floor(std::log10(lo)));
      const int last = static_cast<int>(std::ceil(std::log10(hi)));
      const bool few = last - first <= 3;
      for (int e = first; e <= last; ++e) {
        for (const double m : few ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
          const double v = m * std::pow(10.0, e);
          if (v >= lo * 0.999 && v <= hi * 1.001) t.push_back(v);
        }
      }
      return t;
    }
    const double raw = (hi - lo) / 6.0;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    double step = magnitude;
    for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
      step = m * magnitude;
      if (raw <= step) break;
    }
    for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step)
      t.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
    return t;
  }
};

// Extends [lo, hi] to a range that reads well: from zero for linear axes of positive data, with headroom.
Axis make_axis(double lo, double hi, bool log) {
  Axis a;
  a.log = log;
  if (log) {
    // The nearest 1, 2 or 5 times a power of ten at or beyond the data.
    const auto below = [](double v) {
      const double p = std::pow(10.0, std::floor(std::log10(v)));
      return v >= 5.0 * p ? 5.0 * p : (v >= 2.0 * p ? 2.0 * p : p);
    };
    const auto above = [](double v) {
      const double p = std::pow(10.0, std::floor(std::log10(v)));
      return v <= p ? p : (v <= 2.0 * p ? 2.0 * p : (v <= 5.0 * p ? 5.0 * p : 10.0 * p));
    };
    a.lo = below(lo);
    a.hi = above(hi);
  } else {
    a.lo = lo >= 0.0 ? 0.0 : lo * 1.1;
    a.hi = hi > 0.0 ? hi * 1.1 : 1.0;
    if (a.hi <= a.lo) a.hi = a.lo + 1.0;
  }
  return a;
}

std::string format(double v) {
  char text[32];
  if (v != 0.0 && (std::abs(v) >= 1e6 || std::abs(v) < 1e-3)) {
    std::snprintf(text, sizeof text, "%.0e", v);
  } else {
    std::snprintf(text, sizeof text, "%g", v);
  }
  return text;
}

cv::Size text_size(const std::string& text, double scale) {
  int baseline = 0;
  return cv::getTextSize(text, kFont, scale, 1, &baseline);
}

void dashed(cv::Mat& image, cv::Point a, cv::Point b, const cv::Scalar& color) {
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  const int dashes = std::max(1, static_cast<int>(length / 12.0));
  for (int i = 0; i < dashes; i += 1) {
    const double u0 = static_cast<double>(i) / dashes;
    const double u1 = (i + 0.6) / dashes;
    cv::line(image, a + (b - a) * u0, a + (b - a) * u1, color, 2, cv::LINE_AA);
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o = parse(argc, argv);
  std::map<std::string, std::vector<double>> columns = read_csv(o.csv);
  if (!columns.count(o.x)) fail(o.csv + " has no column " + o.x);
  const std::vector<double>& x = columns[o.x];
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (double v : x) {
    xmin = std::min(xmin, v);
    xmax = std::max(xmax, v);
  }
  for (Series& s : o.series) {
    if (!columns.count(s.column)) fail(o.csv + " has no column " + s.column);
    s.y = columns[s.column];
    for (double v : s.y) {
      if (o.logy && !(v > 0.0)) continue;
      ymin = std::min(ymin, v);
      ymax = std::max(ymax, v);
    }
  }
  if (o.has_hline) {
    ymin = std::min(ymin, o.hline);
    ymax = std::max(ymax, o.hline);
  }
  if (xmin > xmax || ymin > ymax) fail("nothing to draw in " + o.csv);
  Axis ax = o.logx ? make_axis(xmin, xmax, true) : Axis{xmin, xmax > xmin ? xmax : xmin + 1.0, false};
  if (!o.logx) {
    const double pad = 0.03 * (ax.hi - ax.lo);
    ax.lo = xmin >= 0.0 && xmin - pad < 0.0 ? 0.0 : xmin - pad;
    ax.hi += pad;
  }
  const Axis ay = make_axis(ymin, ymax, o.logy);

  cv::Mat image(kHeight, kWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  const int plot_w = kWidth - kLeft - kRight;
  const int plot_h = kHeight - kTop - kBottom;
  const auto px = [&](double v) { return kLeft + static_cast<int>(std::lround(ax.to_unit(v) * plot_w)); };
  const auto py = [&](double v) {
    return kTop + plot_h - static_cast<int>(std::lround(ay.to_unit(v) * plot_h));
  };

  // Grid and ticks.
  for (double t : ax.ticks()) {
    const int p = px(t);
    cv::line(image, {p, kTop}, {p, kTop + plot_h}, kGrid, 1);
    cv::line(image, {p, kTop + plot_h}, {p, kTop + plot_h + 5}, kBlack, 1);
    const std::string label = format(t);
    const cv::Size size = text_size(label, kTickScale);
    cv::putText(image, label, {p - size.width / 2, kTop + plot_h + 8 + size.height}, kFont, kTickScale,
                kBlack, 1, cv::LINE_AA);
  }
  for (double t : ay.ticks()) {
    const int p = py(t);
    cv::line(image, {kLeft, p}, {kLeft + plot_w, p}, kGrid, 1);
    cv::line(image, {kLeft - 5, p}, {kLeft, p}, kBlack, 1);
    const std::string label = format(t);
    const cv::Size size = text_size(label, kTickScale);
    cv::putText(image, label, {kLeft - 9 - size.width, p + size.height / 2}, kFont, kTickScale, kBlack, 1,
                cv::LINE_AA);
  }
  cv::rectangle(image, {kLeft, kTop}, {kLeft + plot_w, kTop + plot_h}, kBlack, 1);

  // Title and axis labels; the y label turned a quarter left.
  {
    const cv::Size size = text_size(o.title, kTitleScale);
    cv::putText(image, o.title, {(kWidth - size.width) / 2, kTop - 22}, kFont, kTitleScale, kBlack, 2,
                cv::LINE_AA);
  }
  {
    const cv::Size size = text_size(o.xlabel, kLabelScale);
    cv::putText(image, o.xlabel, {kLeft + (plot_w - size.width) / 2, kHeight - 20}, kFont, kLabelScale,
                kBlack, 1, cv::LINE_AA);
  }
  if (!o.ylabel.empty()) {
    const cv::Size size = text_size(o.ylabel, kLabelScale);
    cv::Mat label(size.height + 10, size.width + 4, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::putText(label, o.ylabel, {2, size.height + 2}, kFont, kLabelScale, kBlack, 1, cv::LINE_AA);
    cv::Mat turned;
    cv::rotate(label, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
    const int y0 = std::max(0, kTop + (plot_h - turned.rows) / 2);
    turned.copyTo(image(cv::Rect(12, y0, turned.cols, std::min(turned.rows, kHeight - y0))));
  }

  // The goal line, the fit and the series, clipped to the plot.
  std::vector<std::pair<std::string, cv::Scalar>> legend;
  // Every line drawn, in the plot's pixels: the legend goes where it hides the least of them.
  std::vector<std::vector<cv::Point>> drawn;
  cv::Mat plot = image(cv::Rect(kLeft, kTop, plot_w + 1, plot_h + 1));
  const cv::Point origin(kLeft, kTop);
  if (o.has_hline) {
    const cv::Point a = cv::Point(px(ax.lo), py(o.hline)) - origin;
    const cv::Point b = cv::Point(px(ax.hi), py(o.hline)) - origin;
    dashed(plot, a, b, kGoal);
    drawn.push_back({a, b});
    legend.emplace_back(o.hline_label, kGoal);
  }
  if (o.fit && x.size() >= 2) {
    const groundhog::bench::LineFit fit = groundhog::bench::fit_line(x, o.series.front().y);
    const double a = fit.intercept;
    const double b = fit.slope;
    const cv::Point from = cv::Point(px(ax.lo), py(a + b * ax.lo)) - origin;
    const cv::Point to = cv::Point(px(ax.hi), py(a + b * ax.hi)) - origin;
    dashed(plot, from, to, kFitColor);
    drawn.push_back({from, to});
    char text[96];
    std::snprintf(text, sizeof text, "least squares of the first: %.3g + %.4g x", a, b);
    legend.emplace_back(text, kFitColor);
  }
  for (std::size_t s = 0; s < o.series.size(); ++s) {
    const cv::Scalar color = kColors[s % kColors.size()];
    std::vector<cv::Point> points;
    for (std::size_t i = 0; i < x.size() && i < o.series[s].y.size(); ++i) {
      const double v = o.series[s].y[i];
      if (o.logy && !(v > 0.0)) continue;
      points.push_back(cv::Point(px(x[i]), py(v)) - origin);
    }
    for (std::size_t i = 1; i < points.size(); ++i)
      cv::line(plot, points[i - 1], points[i], color, 2, cv::LINE_AA);
    for (const cv::Point& p : points) cv::circle(plot, p, 4, color, cv::FILLED, cv::LINE_AA);
    drawn.push_back(std::move(points));
    legend.emplace_back(o.series[s].label, color);
  }

  // The legend in the plot's corner that hides the least of the lines (the first of those that hide about
  // as little, top left first): the lines sampled every few pixels, the samples under each corner's box
  // counted.
  int widest = 0;
  for (const auto& [label, color] : legend) widest = std::max(widest, text_size(label, kTickScale).width);
  const int row = 22;
  const cv::Size box_size(widest + 52, row * static_cast<int>(legend.size()) + 10);
  const auto hidden = [&](const cv::Rect& box) {
    int count = 0;
    for (const std::vector<cv::Point>& line : drawn) {
      for (std::size_t i = 0; i < line.size(); ++i) {
        const cv::Point a = line[i] + origin;
        const cv::Point b = line[i + 1 < line.size() ? i + 1 : i] + origin;
        const int steps = std::max(1, static_cast<int>(std::hypot(b.x - a.x, b.y - a.y) / 4.0));
        for (int k = 0; k <= steps; ++k)
          count += box.contains(a + (b - a) * (static_cast<double>(k) / steps));
      }
    }
    return count;
  };
  cv::Rect box(kLeft + 12, kTop + 12, box_size.width, box_size.height);
  int least = hidden(box);
  for (const cv::Point corner :
       {cv::Point(kLeft + plot_w - 12 - box_size.width, kTop + 12),
        cv::Point(kLeft + 12, kTop + plot_h - 12 - box_size.height),
        cv::Point(kLeft + plot_w - 12 - box_size.width, kTop + plot_h - 12 - box_size.height)}) {
    const cv::Rect candidate(corner, box_size);
    const int count = hidden(candidate);
    if (count + 2 < least) {  // a few samples are rounding: as many lines under both
      least = count;
      box = candidate;
    }
  }
  cv::rectangle(image, box, cv::Scalar(255, 255, 255), cv::FILLED);
  cv::rectangle(image, box, cv::Scalar(160, 160, 160), 1);
  for (std::size_t i = 0; i < legend.size(); ++i) {
    const int y = box.y + 16 + row * static_cast<int>(i);
    cv::line(image, {box.x + 8, y - 4}, {box.x + 36, y - 4}, legend[i].second, 2, cv::LINE_AA);
    cv::putText(image, legend[i].first, {box.x + 44, y}, kFont, kTickScale, kBlack, 1, cv::LINE_AA);
  }

  if (!cv::imwrite(o.out, image)) fail("cannot write " + o.out);
  return 0;
}
