#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <groundhog/conditioning/rescorla_wagner.h>
#include <groundhog/core/config_problem.h>
#include <groundhog/core/input_error.h>
#include <groundhog/render/color_map.h>
#include <groundhog/render/v_map.h>

#include "canvas.h"

namespace groundhog::render {
namespace {

using detail::Align;
using detail::MarkerShape;
using detail::TextStyle;

// Layout [px].
constexpr int kMargin = 16;        // around everything
constexpr int kTitleHeight = 62;   // two title lines above the map
constexpr int kPanelGap = 24;      // between the map and the colour bar and legend
constexpr int kPanelWidth = 214;   // the colour bar and legend column
constexpr int kFooterHeight = 44;  // the scale bar under the map
constexpr int kColourBarWidth = 22;
constexpr int kLegendRow = 22;
constexpr double kMinCellPxForGrid = 6.0;  // finer grids would be a grey wash: no lines
constexpr double kDenseCellPx = 24.0;      // cells smaller than this get fainter lines (a whole depot)
constexpr double kMinRobotPx = 7.0;        // the robot's radius on screen at least, so it is seen

// Colours. Solid things share one dark grey; the markers take the Okabe-Ito palette, which colour-blind
// eyes tell apart, and which stands out from viridis (no oranges, reds or pinks in it).
constexpr Bgr kBackground = detail::kWhite;
constexpr Bgr kFree = detail::kWhite;
constexpr Bgr kUnknown{205, 205, 205};  // map_server's grey for unknown
constexpr Bgr kOffMap{236, 236, 236};   // inside the view, outside the map
constexpr Bgr kGridLineDense{226, 226, 226};
constexpr Bgr kSolid{72, 72, 72};      // occupied map cells and obstacles
constexpr Bgr kSolidEdge{35, 35, 35};  // obstacle outlines and walls
constexpr double kSolidOverCell =
    0.55;                            // a solid pixel under a V cell: this much of the grey over the colour
constexpr Bgr kHazard{40, 40, 200};  // red
constexpr double kHazardFill = 0.22;
constexpr Bgr kRobot{60, 190, 40};  // the thesis's green robot
constexpr Bgr kRobotEdge{0, 70, 0};
constexpr Bgr kTrail{40, 140, 20};
constexpr double kTrailOpacity = 0.6;  // a V cell under the trail still shows its colour, tinted
// A V cell's rim, kept clear of the trail and the markers: a sixteenth of its width, 2 px at least so it
// shows on a whole depot's 16 px cells, 3 px at most so that a marker crossing it keeps its shape.
constexpr double kRimFraction = 1.0 / 16.0;
constexpr int kMinRimPx = 2;
constexpr int kMaxRimPx = 3;
constexpr Bgr kBox{20, 70, 150};           // brown
constexpr Bgr kPerson{180, 90, 20};        // dark blue
constexpr double kLabelCardOpacity = 0.8;  // a preview label's card over what is beneath it
constexpr Bgr kMarkerEdge{20, 20, 20};

struct EventStyle {
  MarkerShape shape;
  Bgr fill;
};

// One marker a type, in the order of conditioning::kAllEventTypes.
constexpr std::array<EventStyle, conditioning::kEventTypeCount> kEventStyles = {{
    {MarkerShape::kTriangleUp, {0, 159, 230}},      // hit_left: orange
    {MarkerShape::kSquare, {0, 94, 213}},           // hit_front: vermillion
    {MarkerShape::kTriangleDown, {167, 121, 204}},  // hit_right: reddish purple
    {MarkerShape::kDiamond, {233, 180, 86}},        // approach: sky blue
    {MarkerShape::kCircle, {178, 114, 0}},          // approached: blue
    {MarkerShape::kCross, {30, 20, 230}},           // danger: red
}};

const TextStyle kTitleStyle{0.75, detail::kText, true};
const TextStyle kSubtitleStyle{0.5, detail::kTextMuted, false};
const TextStyle kHeadingStyle{0.5, detail::kText, true};
const TextStyle kLabelStyle{0.45, detail::kText, false};
const TextStyle kNoteStyle{0.4, detail::kTextMuted, false};

std::string two_digits(int value) {
  std::array<char, 16> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%02d", value);
  return buffer.data();
}

std::string title_line(const VMapScene& scene) {
  if (!scene.title.empty()) return scene.title;
  const int hour = scene.v_map.hour;
  std::string title = scene.scenario_name.empty() ? "" : scene.scenario_name + " - ";
  if (scene.day < 0) {
    // A memory drawn outside a run: only the map's hour, and its weekday when it has one.
    if (scene.v_map.weekday) title += std::string(weekday_name(*scene.v_map.weekday)) + " ";
    return title + two_digits(hour) + ":00";
  }
  title += "day " + std::to_string(scene.day + 1) + ", " + std::string(weekday_name(scene.weekday)) + " " +
           two_digits(hour) + ":00";
  return title;
}

std::string subtitle_line(const VMapScene& scene, int coloured, double v_highest) {
  std::string text = scene.v_map.what + "   " + std::to_string(coloured) +
                     (coloured == 1 ? " cell" : " cells") + " with V > 0";
  if (coloured > 0) text += ", highest " + fixed_text(v_highest, 1);
  return text;
}

// A round length [m] for the scale bar (1, 2 or 5 times a power of ten), at most a quarter of the view's
// width.
double scale_bar_length(double view_width) {
  const double limit = 0.25 * view_width;
  const double power = std::pow(10.0, std::floor(std::log10(limit)));
  for (const double nice : {5.0, 2.0, 1.0}) {
    if (nice * power <= limit) return nice * power;
  }
  return power;  // not reached: power <= limit
}

// Where each pixel column or row of the plot falls in the map's cells (-1 off the map), so the underlay is
// one lookup a pixel.
std::vector<int> map_indices(int pixels, double first_centre_m, double step_m, double origin_m,
                             double resolution, int cells) {
  std::vector<int> out(static_cast<std::size_t>(pixels));
  for (int k = 0; k < pixels; ++k) {
    const double f = std::floor((first_centre_m + step_m * k - origin_m) / resolution);
    out[static_cast<std::size_t>(k)] = f >= 0.0 && f < cells ? static_cast<int>(f) : -1;
  }
  return out;
}

Bgr occupancy_colour(Occupancy value) {
  switch (value) {
    case Occupancy::kFree:
      return kFree;
    case Occupancy::kOccupied:
      return kSolid;
    case Occupancy::kUnknown:
      return kUnknown;
  }
  return kUnknown;
}

// The map's cell under each pixel column and row of a plot of `columns` x `rows` pixels (-1 off the map).
struct UnderlayCells {
  std::vector<int> column;
  std::vector<int> row;
};

UnderlayCells underlay_cells(const OccupancyGrid& map, const ViewTransform& local, int columns, int rows) {
  const double step = 1.0 / local.pixels_per_metre();
  const Eigen::Vector2d first = local.to_world({0.5, 0.5});  // the centre of the top-left pixel
  return {map_indices(columns, first.x(), step, map.origin().x(), map.resolution(), map.width()),
          map_indices(rows, first.y(), -step, map.origin().y(), map.resolution(), map.height())};
}

bool has_cells(const OccupancyGrid* map) { return map != nullptr && map->width() > 0 && map->height() > 0; }

// Whether the plot shows any of the map's unknown cells, which the legend then explains.
bool shows_unknown(const OccupancyGrid* map, const ViewTransform& local, int columns, int rows) {
  if (!has_cells(map)) return false;
  const UnderlayCells cells = underlay_cells(*map, local, columns, rows);
  for (const int j : cells.row) {
    if (j < 0) continue;
    for (const int i : cells.column) {
      if (i >= 0 && map->at(i, j) == Occupancy::kUnknown) return true;
    }
  }
  return false;
}

// The map (or a blank background) into the plot, and the mask of solid pixels.
void draw_underlay(cv::Mat& plot, cv::Mat& solid, const OccupancyGrid* map, const ViewTransform& local) {
  if (!has_cells(map)) {
    plot.setTo(detail::scalar(kBackground));
    return;
  }
  const UnderlayCells cells = underlay_cells(*map, local, plot.cols, plot.rows);
  const std::vector<int>& column_cell = cells.column;
  const std::vector<int>& row_cell = cells.row;
  for (int y = 0; y < plot.rows; ++y) {
    auto* row = plot.ptr<cv::Vec3b>(y);
    auto* solid_row = solid.ptr<std::uint8_t>(y);
    const int j = row_cell[static_cast<std::size_t>(y)];
    for (int x = 0; x < plot.cols; ++x) {
      const int i = column_cell[static_cast<std::size_t>(x)];
      Bgr c = kOffMap;
      if (i >= 0 && j >= 0) {
        const Occupancy value = map->at(i, j);
        c = occupancy_colour(value);
        if (value == Occupancy::kOccupied) solid_row[x] = 1;
      }
      row[x] = cv::Vec3b(c.b, c.g, c.r);
    }
  }
}

std::vector<cv::Point> fixed_polygon(const ViewTransform& local, std::span<const Eigen::Vector2d> points) {
  std::vector<cv::Point> out;
  out.reserve(points.size());
  for (const Eigen::Vector2d& p : points) out.push_back(detail::fixed_point(local.to_pixel(p)));
  return out;
}

// The pixel boundary nearest a continuous coordinate: a cell from edge a to edge b covers pixels a .. b - 1,
// so neighbouring cells neither overlap nor leave a gap.
int pixel_edge(double px) { return static_cast<int>(std::lround(px)); }

struct CellPixels {
  cv::Rect rect;  // clipped to the plot
  Bgr colour;
  double v;
};

// Fills the cells of the layer with V > 0; returns them clipped to the plot, in row-major order.
std::vector<CellPixels> draw_cells(cv::Mat& plot, cv::Mat& coloured, const VMapScene& scene,
                                   const ViewTransform& local, double v_max) {
  const conditioning::Grid& grid = scene.v_map.grid;
  const cv::Rect bounds(0, 0, plot.cols, plot.rows);
  std::vector<CellPixels> cells;
  for (const auto& [cell, v] : scene.v_map.cells) {
    if (!(v > 0.0)) continue;
    const Eigen::Vector2d lo = grid.origin() + grid.cell_size() * Eigen::Vector2d(cell.x, cell.y);
    const Eigen::Vector2d top_left = local.to_pixel({lo.x(), lo.y() + grid.cell_size()});
    const Eigen::Vector2d bottom_right = local.to_pixel({lo.x() + grid.cell_size(), lo.y()});
    const int x0 = pixel_edge(top_left.x());
    const int y0 = pixel_edge(top_left.y());
    const cv::Rect rect =
        cv::Rect(x0, y0, pixel_edge(bottom_right.x()) - x0, pixel_edge(bottom_right.y()) - y0) & bounds;
    if (rect.area() <= 0) continue;
    const Bgr colour = v_color(v, v_max);
    plot(rect).setTo(detail::scalar(colour));
    coloured(rect).setTo(1);
    cells.push_back({rect, colour, v});
  }
  return cells;
}

void draw_grid_lines(cv::Mat& plot, const conditioning::Grid& grid, const ViewTransform& local, Bgr line) {
  const Eigen::Vector2d top_left =
      local.to_pixel(grid.origin() + Eigen::Vector2d(0.0, grid.cell_size() * grid.rows()));
  const Eigen::Vector2d bottom_right =
      local.to_pixel(grid.origin() + Eigen::Vector2d(grid.cell_size() * grid.cols(), 0.0));
  const int x_first = std::max(0, pixel_edge(top_left.x()));
  const int x_last = std::min(plot.cols - 1, pixel_edge(bottom_right.x()));
  const int y_first = std::max(0, pixel_edge(top_left.y()));
  const int y_last = std::min(plot.rows - 1, pixel_edge(bottom_right.y()));
  if (x_first > x_last || y_first > y_last) return;
  const cv::Scalar colour = detail::scalar(line);
  for (std::int32_t k = 0; k <= grid.cols(); ++k) {
    const int x = pixel_edge(local.to_pixel(grid.origin() + Eigen::Vector2d(grid.cell_size() * k, 0.0)).x());
    if (x >= 0 && x < plot.cols) cv::line(plot, {x, y_first}, {x, y_last}, colour, 1, cv::LINE_8);
  }
  for (std::int32_t k = 0; k <= grid.rows(); ++k) {
    const int y = pixel_edge(local.to_pixel(grid.origin() + Eigen::Vector2d(0.0, grid.cell_size() * k)).y());
    if (y >= 0 && y < plot.rows) cv::line(plot, {x_first, y}, {x_last, y}, colour, 1, cv::LINE_8);
  }
}

// Solid pixels: plain grey, or the grey laid over a V cell's colour so the cell still shows.
void apply_solid(cv::Mat& plot, const cv::Mat& solid, const cv::Mat& coloured) {
  const cv::Vec3b grey(kSolid.b, kSolid.g, kSolid.r);
  for (int y = 0; y < plot.rows; ++y) {
    auto* row = plot.ptr<cv::Vec3b>(y);
    const auto* solid_row = solid.ptr<std::uint8_t>(y);
    const auto* coloured_row = coloured.ptr<std::uint8_t>(y);
    for (int x = 0; x < plot.cols; ++x) {
      if (!solid_row[x]) continue;
      if (!coloured_row[x]) {
        row[x] = grey;
        continue;
      }
      const Bgr over = detail::mix({row[x][0], row[x][1], row[x][2]}, kSolid, kSolidOverCell);
      row[x] = cv::Vec3b(over.b, over.g, over.r);
    }
  }
}

std::string v_text(double v) { return v < 1.0 ? "<1" : std::to_string(static_cast<int>(std::lround(v))); }

// V in each cell large enough, in black on light colours and white on dark ones, as large as fits.
void draw_values(cv::Mat& plot, const std::vector<CellPixels>& cells, double cell_px) {
  for (const CellPixels& cell : cells) {
    const std::string text = v_text(cell.v);
    TextStyle style{0.6, luma(cell.colour) > 128.0 ? detail::kBlack : detail::kWhite, false};
    // The largest size whose "100" fits 3/4 of the cell across and half of it up.
    while (style.scale > 0.3) {
      const cv::Size size = detail::text_size("100", style);
      if (size.width <= 0.75 * cell_px && size.height <= 0.5 * cell_px) break;
      style.scale -= 0.05;
    }
    const cv::Size size = detail::text_size(text, style);
    const int cx = cell.rect.x + cell.rect.width / 2;
    const int cy = cell.rect.y + cell.rect.height / 2;
    detail::draw_text(plot, text, cx, cy + size.height / 2, style, Align::kCenter);
  }
}

void draw_robot(cv::Mat& canvas, const Eigen::Vector2d& centre, double theta, double radius) {
  const cv::Point c = detail::fixed_point(centre);
  cv::circle(canvas, c, detail::fixed_length(radius), detail::scalar(kRobot), cv::FILLED, cv::LINE_AA,
             detail::kShift);
  cv::circle(canvas, c, detail::fixed_length(radius), detail::scalar(kRobotEdge), 2, cv::LINE_AA,
             detail::kShift);
  // Image y runs down, so the heading's y flips.
  const Eigen::Vector2d tip = centre + 1.6 * radius * Eigen::Vector2d(std::cos(theta), -std::sin(theta));
  cv::line(canvas, c, detail::fixed_point(tip), detail::scalar(kRobotEdge), 2, cv::LINE_AA, detail::kShift);
}

double marker_radius(double pixels_per_metre) { return std::clamp(0.08 * pixels_per_metre, 5.0, 8.0); }

int trail_thickness(double pixels_per_metre) {
  return std::clamp(static_cast<int>(std::lround(0.02 * pixels_per_metre)), 1, 2);
}

// The trail, blended over what is under it; where it crosses itself it is no darker than once.
void draw_trail(cv::Mat& plot, const ViewTransform& local, std::span<const Eigen::Vector2d> trail) {
  if (trail.size() < 2) return;
  cv::Mat coverage(plot.rows, plot.cols, CV_8UC1, cv::Scalar(0));
  cv::polylines(coverage, fixed_polygon(local, trail), false, cv::Scalar(255),
                trail_thickness(local.pixels_per_metre()), cv::LINE_AA, detail::kShift);
  for (int y = 0; y < plot.rows; ++y) {
    auto* row = plot.ptr<cv::Vec3b>(y);
    const auto* cover_row = coverage.ptr<std::uint8_t>(y);
    for (int x = 0; x < plot.cols; ++x) {
      if (cover_row[x] == 0) continue;
      const Bgr over =
          detail::mix({row[x][0], row[x][1], row[x][2]}, kTrail, kTrailOpacity * cover_row[x] / 255.0);
      row[x] = cv::Vec3b(over.b, over.g, over.r);
    }
  }
}

// The rim of each V cell: where the trail and the markers give way, so that every cell with V > 0 keeps
// its colour however busy the hour was.
cv::Mat cell_rims(const cv::Mat& plot, const std::vector<CellPixels>& cells, double cell_px) {
  const int rim = std::clamp(static_cast<int>(std::lround(kRimFraction * cell_px)), kMinRimPx, kMaxRimPx);
  cv::Mat rims(plot.rows, plot.cols, CV_8UC1, cv::Scalar(0));
  for (const CellPixels& cell : cells) {
    rims(cell.rect).setTo(1);
    const cv::Rect inner(cell.rect.x + rim, cell.rect.y + rim, cell.rect.width - 2 * rim,
                         cell.rect.height - 2 * rim);
    if (inner.width > 0 && inner.height > 0) rims(inner).setTo(0);
  }
  return rims;
}

void draw_world(cv::Mat& plot, const VMapScene& scene, const ViewTransform& local, const VMapStyle& style,
                const OccupancyGrid* map) {
  cv::Mat solid(plot.rows, plot.cols, CV_8UC1, cv::Scalar(0));
  cv::Mat coloured(plot.rows, plot.cols, CV_8UC1, cv::Scalar(0));
  draw_underlay(plot, solid, map, local);
  if (scene.world != nullptr) {
    for (const sim::ConvexObstacle& obstacle : scene.world->obstacles) {
      cv::fillConvexPoly(solid, fixed_polygon(local, obstacle.vertices), cv::Scalar(1), cv::LINE_8,
                         detail::kShift);
    }
  }
  const double v_max = scene.conditioning.lambda_present;
  const std::vector<CellPixels> cells = draw_cells(plot, coloured, scene, local, v_max);
  const conditioning::Grid& grid = scene.v_map.grid;
  const double cell_px = grid.cell_size() * local.pixels_per_metre();
  if (style.show_grid_lines && cell_px >= kMinCellPxForGrid) {
    draw_grid_lines(plot, grid, local, cell_px < kDenseCellPx ? kGridLineDense : detail::kGridLine);
  }
  apply_solid(plot, solid, coloured);

  if (scene.world != nullptr) {
    const double hour_start = scene.v_map.hour * kSecondsPerHour;  // [s] since midnight
    for (const sim::HazardConfig& hazard : scene.world->hazards) {
      // Within a run, a hazard is drawn in the hours its window is open on the day; outside one, always.
      const CalendarWindow& w = hazard.window;
      if (scene.day >= 0 &&
          !(w.on_day(scene.day, scene.weekday) && w.from < hour_start + kSecondsPerHour && w.to > hour_start))
        continue;
      const std::vector<cv::Point> polygon = fixed_polygon(local, hazard.polygon);
      cv::Mat tint = plot.clone();
      cv::fillPoly(tint, std::vector<std::vector<cv::Point>>{polygon}, detail::scalar(kHazard), cv::LINE_AA,
                   detail::kShift);
      cv::addWeighted(tint, kHazardFill, plot, 1.0 - kHazardFill, 0.0, tint);
      // The tint leaves the V cells their colour, which the colour bar reads.
      tint.copyTo(plot, coloured == 0);
      cv::polylines(plot, polygon, true, detail::scalar(kHazard), 2, cv::LINE_AA, detail::kShift);
    }
    for (const sim::ConvexObstacle& obstacle : scene.world->obstacles) {
      cv::polylines(plot, fixed_polygon(local, obstacle.vertices), true, detail::scalar(kSolidEdge), 1,
                    cv::LINE_AA, detail::kShift);
    }
    const int wall_px = std::max(2, static_cast<int>(std::lround(0.03 * local.pixels_per_metre())));
    for (const sim::WallSegment& wall : scene.world->walls) {
      cv::line(plot, detail::fixed_point(local.to_pixel(wall.a)), detail::fixed_point(local.to_pixel(wall.b)),
               detail::scalar(kSolidEdge), wall_px, cv::LINE_AA, detail::kShift);
    }
  }
  if (style.show_values && cell_px >= style.min_cell_px_for_values) draw_values(plot, cells, cell_px);

  for (const sim::BoxState& box : scene.boxes) {
    const Eigen::Rotation2Dd rotation(box.pose.theta);
    std::vector<Eigen::Vector2d> corners;
    for (const auto& [sx, sy] : {std::pair{-1, -1}, std::pair{1, -1}, std::pair{1, 1}, std::pair{-1, 1}}) {
      corners.push_back(box.pose.p_W +
                        rotation * Eigen::Vector2d(0.5 * sx * box.size.x(), 0.5 * sy * box.size.y()));
    }
    cv::polylines(plot, fixed_polygon(local, corners), true, detail::scalar(kBox), 2, cv::LINE_AA,
                  detail::kShift);
  }
  for (const sim::PersonState& person : scene.people) {
    cv::circle(plot, detail::fixed_point(local.to_pixel(person.p_W)),
               detail::fixed_length(std::max(3.0, person.radius * local.pixels_per_metre())),
               detail::scalar(kPerson), 2, cv::LINE_AA, detail::kShift);
  }
  // The trail and the markers mostly lie on V cells (an event raises the cell it is placed in): they are
  // drawn see-through and hollow, and give way to the cells' rims. Only the robot is drawn over all.
  const cv::Mat under = plot.clone();
  draw_trail(plot, local, scene.trail);
  const double marker = marker_radius(local.pixels_per_metre());
  for (const EventMarker& event : scene.events) {
    const EventStyle& look = kEventStyles[conditioning::index_of(event.type)];
    detail::draw_hollow_marker(plot, local.to_pixel(event.p_W), look.shape, marker, look.fill, kMarkerEdge);
  }
  under.copyTo(plot, cell_rims(plot, cells, cell_px));
  for (const std::vector<Eigen::Vector2d>& route : scene.routes) {
    std::vector<Eigen::Vector2d> px;
    for (const Eigen::Vector2d& p : route) px.push_back(local.to_pixel(p));
    detail::draw_dashed_polyline(plot, px, kPerson, 2, 8.0, 5.0);
  }
  if (scene.robot) {
    draw_robot(plot, local.to_pixel(scene.robot->p_W), scene.robot->theta,
               std::max(kMinRobotPx, scene.robot_radius * local.pixels_per_metre()));
  }
  // Labels last, each on a white card so that it reads over walls and cells; left of its dot where it would
  // leave the plot, and moved down a line while it would cover one drawn before.
  std::vector<cv::Rect> taken;
  const detail::TextStyle text_style{0.42, detail::kText, false};
  for (const MapLabel& label : scene.labels) {
    const Eigen::Vector2d at = local.to_pixel(label.p_W);
    cv::circle(plot, detail::fixed_point(at), detail::fixed_length(3.0), detail::scalar(detail::kText), -1,
               cv::LINE_AA, detail::kShift);
    const cv::Size size = detail::text_size(label.text, text_style);
    int x = static_cast<int>(std::lround(at.x())) + 6;
    if (x + size.width > plot.cols - 2)
      x = std::max(2, static_cast<int>(std::lround(at.x())) - 6 - size.width);
    int y = static_cast<int>(std::lround(at.y())) + 4;
    const auto overlaps = [&](int top) {
      const cv::Rect box(x - 1, top - size.height - 2, size.width + 2, size.height + 5);
      for (const cv::Rect& r : taken)
        if ((box & r).area() > 0) return true;
      return false;
    };
    for (int tries = 0; tries < 20 && overlaps(y); ++tries) y += size.height + 5;
    taken.emplace_back(x - 1, y - size.height - 2, size.width + 2, size.height + 5);
    // A white card under the text, what is beneath faintly showing through.
    const cv::Rect card = cv::Rect(x - 3, y - size.height - 3, size.width + 6, size.height + 7) &
                          cv::Rect(0, 0, plot.cols, plot.rows);
    cv::Mat beneath = plot(card);
    cv::addWeighted(beneath, 1.0 - kLabelCardOpacity,
                    cv::Mat(beneath.size(), beneath.type(), cv::Scalar::all(255)), kLabelCardOpacity, 0.0,
                    beneath);
    detail::draw_text(plot, label.text, x, y, text_style);
  }
}

// The colour bar and its ticks, with its heading at (x, y); returns the bar's rectangle.
PixelRect draw_colour_bar(cv::Mat& canvas, int x, int y, int bar_height, double v_max) {
  detail::draw_text(canvas, "V, associative strength", x, y + 14, kHeadingStyle);
  const PixelRect bar{x, y + 26, kColourBarWidth, bar_height};
  for (int row = 0; row < bar.height; ++row) {
    const double v = v_max * (1.0 - static_cast<double>(row) / (bar.height - 1));
    const Bgr c = v_color(v, v_max);
    cv::line(canvas, {bar.x, bar.y + row}, {bar.x + bar.width - 1, bar.y + row}, detail::scalar(c), 1,
             cv::LINE_8);
  }
  cv::rectangle(canvas, cv::Rect(bar.x - 1, bar.y - 1, bar.width + 2, bar.height + 2),
                detail::scalar(detail::kFrame), 1, cv::LINE_8);
  const double step = detail::nice_step(v_max, 5);
  for (double v = 0.0; v <= v_max + 1e-9 * v_max; v += step) {
    const int row = bar.y + static_cast<int>(std::lround((1.0 - v / v_max) * (bar.height - 1)));
    cv::line(canvas, {bar.x + bar.width, row}, {bar.x + bar.width + 4, row}, detail::scalar(detail::kText), 1,
             cv::LINE_8);
    const int half = detail::text_size("0", kLabelStyle).height / 2;
    detail::draw_text(canvas, fixed_text(v, 2), bar.x + bar.width + 8, row + half, kLabelStyle);
  }
  detail::draw_text(canvas, "V = 0: cell left clear", x, bar.y + bar.height + 20, kNoteStyle);
  return bar;
}

// What the legend lists: a run's map shows a trail and events; a preview shows the crowds' walks instead.
struct LegendItems {
  bool preview = false;
  bool hazards = false;
  bool routes = false;
  const char* unknown = nullptr;  // what the map's unknown cells shown are, when there are any
};

// What the map's unknown cells are to the robot, as the legend says it.
const char* unknown_meaning(const sim::WorldConfig* world) {
  if (world == nullptr) return "unknown (map)";
  switch (world->unknown_space) {
    case sim::UnknownSpace::kSolid:
      return "unknown, a wall";
    case sim::UnknownSpace::kFree:
      return "unknown, free floor";
    case sim::UnknownSpace::kPlannerOnly:
      return "unknown, planner keeps out";
  }
  return "unknown (map)";
}

// One row of the legend: a heading (no icon), `gap` pixels below the row before it, or an icon drawn centred
// at a point and its label.
struct LegendRow {
  std::string text;
  std::function<void(cv::Mat&, const Eigen::Vector2d&)> icon;  // empty for a heading
  int gap = 0;                                                 // [px], above a heading
  int height() const { return icon ? kLegendRow : gap + 20; }
};

// The legend's rows, which both its height and its drawing follow.
std::vector<LegendRow> legend_rows(const LegendItems& items) {
  const auto box_icon = [](const Eigen::Vector2d& c) {  // the rectangle of a box's or solid's icon
    return cv::Rect(static_cast<int>(c.x()) - 9, static_cast<int>(c.y()) - 6, 19, 12);
  };
  std::vector<LegendRow> rows;
  rows.push_back({"Legend", {}});
  rows.push_back({items.preview ? "robot at its start" : "robot and heading",
                  [](cv::Mat& canvas, const Eigen::Vector2d& c) { draw_robot(canvas, c, 0.0, 7.0); }});
  if (!items.preview) {
    rows.push_back(
        {"trail", [](cv::Mat& canvas, const Eigen::Vector2d& c) {
           const cv::Scalar ink = detail::scalar(detail::mix(detail::kWhite, kTrail, kTrailOpacity));
           cv::line(canvas, detail::fixed_point(c + Eigen::Vector2d(-10, 4)),
                    detail::fixed_point(c + Eigen::Vector2d(-2, -3)), ink, 2, cv::LINE_AA, detail::kShift);
           cv::line(canvas, detail::fixed_point(c + Eigen::Vector2d(-2, -3)),
                    detail::fixed_point(c + Eigen::Vector2d(10, 2)), ink, 2, cv::LINE_AA, detail::kShift);
         }});
  }
  rows.push_back({"box (calendar object)", [box_icon](cv::Mat& canvas, const Eigen::Vector2d& c) {
                    cv::rectangle(canvas, box_icon(c), detail::scalar(kBox), 2, cv::LINE_AA);
                  }});
  if (!items.preview) {
    rows.push_back({"person", [](cv::Mat& canvas, const Eigen::Vector2d& c) {
                      cv::circle(canvas, detail::fixed_point(c), detail::fixed_length(7.0),
                                 detail::scalar(kPerson), 2, cv::LINE_AA, detail::kShift);
                    }});
  } else if (items.routes) {
    rows.push_back({"a crowd's walk", [](cv::Mat& canvas, const Eigen::Vector2d& c) {
                      const std::vector<Eigen::Vector2d> walk = {c + Eigen::Vector2d(-10, 0),
                                                                 c + Eigen::Vector2d(10, 0)};
                      detail::draw_dashed_polyline(canvas, walk, kPerson, 2, 6.0, 4.0);
                    }});
  }
  rows.push_back({"wall, obstacle, map", [box_icon](cv::Mat& canvas, const Eigen::Vector2d& c) {
                    cv::rectangle(canvas, box_icon(c), detail::scalar(kSolid), cv::FILLED);
                  }});
  if (items.unknown != nullptr) {
    rows.push_back({items.unknown, [box_icon](cv::Mat& canvas, const Eigen::Vector2d& c) {
                      cv::rectangle(canvas, box_icon(c), detail::scalar(kUnknown), cv::FILLED);
                    }});
  }
  if (items.hazards) {
    rows.push_back({"hazard (wheel drop)", [box_icon](cv::Mat& canvas, const Eigen::Vector2d& c) {
                      const cv::Rect r = box_icon(c);
                      canvas(r).setTo(detail::scalar(detail::mix(detail::kWhite, kHazard, kHazardFill)));
                      cv::rectangle(canvas, r, detail::scalar(kHazard), 2, cv::LINE_AA);
                    }});
  }
  if (items.preview) return rows;
  rows.push_back({"Events, where they hit", {}, 6});
  for (const conditioning::EventType type : conditioning::kAllEventTypes) {
    rows.push_back(
        {std::string(conditioning::event_name(type)), [type](cv::Mat& canvas, const Eigen::Vector2d& c) {
           const EventStyle& look = kEventStyles[conditioning::index_of(type)];
           detail::draw_hollow_marker(canvas, c, look.shape, 6.0, look.fill, kMarkerEdge);
         }});
  }
  return rows;
}

constexpr int kLegendLabelX = 32;  // [px] from the legend's left edge to its labels

int legend_height(const std::vector<LegendRow>& rows) {
  int height = 0;
  for (const LegendRow& r : rows) height += r.height();
  return height;
}

// The column of the colour bar and the legend: wide enough for its longest label.
int panel_width(const std::vector<LegendRow>& rows) {
  int width = kPanelWidth;
  for (const LegendRow& r : rows) {
    width = std::max(width, r.icon ? kLegendLabelX + detail::text_size(r.text, kLabelStyle).width + 4
                                   : detail::text_size(r.text, kHeadingStyle).width + 4);
  }
  return width;
}

// The legend, from (x, y); returns its rectangle.
PixelRect draw_legend(cv::Mat& canvas, int x, int y, const std::vector<LegendRow>& rows) {
  const int icon_x = x + 12;  // centre of the icons
  const int label_x = x + kLegendLabelX;
  const int half = detail::text_size("A", kLabelStyle).height / 2;
  int row = y;
  for (const LegendRow& r : rows) {
    if (r.icon) {
      r.icon(canvas, Eigen::Vector2d(icon_x + 0.5, row + kLegendRow / 2 + 0.5));
      detail::draw_text(canvas, r.text, label_x, row + kLegendRow / 2 + half, kLabelStyle);
    } else {
      detail::draw_text(canvas, r.text, x, row + r.gap + 14, kHeadingStyle);
    }
    row += r.height();
  }
  return {x, y, panel_width(rows), row - y};
}

// The row under the plot: a scale bar, its length, and a note on the grid.
struct ScaleBar {
  int length_px;
  std::string label;  // "5 m"
  std::string note;   // "grid: 0.40 m cells, 78 x 40"

  ScaleBar(const ViewTransform& transform, const conditioning::Grid& grid) {
    const double length = scale_bar_length(transform.view().sizes().x());
    length_px = static_cast<int>(std::lround(length * transform.pixels_per_metre()));
    label = fixed_text(length, 2) + " m";
    note = "grid: " + fixed_text(grid.cell_size(), 2) + " m cells, " + std::to_string(grid.cols()) + " x " +
           std::to_string(grid.rows());
  }
  int note_x() const { return length_px + 8 + detail::text_size(label, kLabelStyle).width + 24; }
  // [px] from the plot's left edge to the end of the note.
  int width() const { return note_x() + detail::text_size(note, kNoteStyle).width; }

  // Draws the row under `plot`; returns its rectangle.
  PixelRect draw(cv::Mat& canvas, const PixelRect& plot) const {
    const int x0 = plot.x;
    const int y = plot.y + plot.height + 24;
    const cv::Scalar ink = detail::scalar(detail::kText);
    cv::line(canvas, {x0, y}, {x0 + length_px, y}, ink, 3, cv::LINE_8);
    cv::line(canvas, {x0, y - 6}, {x0, y + 4}, ink, 1, cv::LINE_8);
    cv::line(canvas, {x0 + length_px, y - 6}, {x0 + length_px, y + 4}, ink, 1, cv::LINE_8);
    detail::draw_text(canvas, label, x0 + length_px + 8, y + 5, kLabelStyle);
    detail::draw_text(canvas, note, x0 + note_x(), y + 5, kNoteStyle);
    return {x0, y - 6, width(), 12};
  }
};

}  // namespace

double v_map_scale(const VMapStyle& style, double world_width) {
  return render::v_map_scale(style.pixels_per_metre, world_width);
}

VMapPicture render_v_map(const VMapScene& scene, const VMapStyle& style) {
  const conditioning::Grid& grid = scene.v_map.grid;
  const OccupancyGrid* map = scene.map;
  if (map == nullptr && scene.world != nullptr && scene.world->map) map = &*scene.world->map;

  const VMapFrame frame = v_map_frame(scene.world, map, grid, style.pixels_per_metre, style.view);
  if (const std::string problem = frame.problem(); !problem.empty()) throw InputError("V-map: " + problem);
  const Eigen::AlignedBox2d& view = frame.view;
  const double ppm = frame.pixels_per_metre;
  const double plot_w = frame.width_px;
  const double plot_h = frame.height_px;

  int coloured = 0;
  double v_highest = 0.0;
  for (const conditioning::CostCell& c : scene.v_map.cells) {
    if (c.v > 0.0) ++coloured;
    v_highest = std::max(v_highest, c.v);
  }
  const std::string title = title_line(scene);
  const std::string subtitle = scene.preview ? scene.v_map.what : subtitle_line(scene, coloured, v_highest);

  const bool unknown = shows_unknown(map, ViewTransform(view, ppm, Eigen::Vector2d::Zero()),
                                     static_cast<int>(plot_w), static_cast<int>(plot_h));
  const LegendItems items{scene.preview, scene.world != nullptr && !scene.world->hazards.empty(),
                          !scene.routes.empty(), unknown ? unknown_meaning(scene.world) : nullptr};
  const std::vector<LegendRow> legend = legend_rows(items);
  VMapPicture picture;
  picture.plot = {kMargin, kTitleHeight, static_cast<int>(plot_w), static_cast<int>(plot_h)};
  const int bar_height = scene.preview ? 0 : std::clamp(static_cast<int>(0.4 * plot_h), 140, 240);
  const int panel_height = (scene.preview ? 0 : 26 + bar_height + 34) + legend_height(legend);
  picture.transform = ViewTransform(view, ppm, Eigen::Vector2d(picture.plot.x, picture.plot.y));
  const ScaleBar scale_bar(picture.transform, grid);
  // Right of the plot and of the row under it, which a narrow plot is narrower than.
  const int panel_x = picture.plot.x + std::max(picture.plot.width, scale_bar.width()) + kPanelGap;
  const int text_width = std::max(detail::text_size(title, kTitleStyle).width,
                                  detail::text_size(subtitle, kSubtitleStyle).width);
  const int width = std::max(panel_x + panel_width(legend) + kMargin, text_width + 2 * kMargin);
  const int height =
      std::max(kTitleHeight + picture.plot.height + kFooterHeight, kTitleHeight + panel_height + kMargin);

  picture.image = Image(width, height, kBackground);
  cv::Mat canvas = detail::as_mat(picture.image);

  cv::Mat plot = canvas(cv::Rect(picture.plot.x, picture.plot.y, picture.plot.width, picture.plot.height));
  draw_world(plot, scene, picture.transform.moved_to(Eigen::Vector2d::Zero()), style, map);
  cv::rectangle(
      canvas,
      cv::Rect(picture.plot.x - 1, picture.plot.y - 1, picture.plot.width + 2, picture.plot.height + 2),
      detail::scalar(detail::kFrame), 1, cv::LINE_8);

  detail::draw_text(canvas, title, kMargin, 28, kTitleStyle);
  detail::draw_text(canvas, subtitle, kMargin, 50, kSubtitleStyle);
  picture.title = {kMargin, 8, text_width, 48};

  if (scene.preview) {
    picture.legend = draw_legend(canvas, panel_x, kTitleHeight, legend);
  } else {
    picture.colour_bar =
        draw_colour_bar(canvas, panel_x, kTitleHeight, bar_height, scene.conditioning.lambda_present);
    picture.legend =
        draw_legend(canvas, panel_x, picture.colour_bar.y + picture.colour_bar.height + 34, legend);
  }
  picture.scale_bar = scale_bar.draw(canvas, picture.plot);
  return picture;
}

}  // namespace groundhog::render
