#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <groundhog/conditioning/memory.h>
#include <groundhog/conditioning/rescorla_wagner.h>
#include <groundhog/conditioning/rescorla_wagner_model.h>
#include <groundhog/core/input_error.h>
#include <groundhog/core/occupancy_grid.h>
#include <groundhog/render/color_map.h>
#include <groundhog/render/learning_curve.h>
#include <groundhog/render/png.h>
#include <groundhog/render/time_lapse_writer.h>
#include <groundhog/render/v_map.h>
#include <groundhog/sim/box_state.h>
#include <groundhog/sim/person_state.h>
#include <groundhog/sim/world_config.h>

#include "pixels.h"

namespace groundhog::render {
namespace {

namespace fs = std::filesystem;
using conditioning::CellIndex;
using conditioning::EventType;
using conditioning::Grid;
using conditioning::LayerKeying;
using conditioning::Memory;
using pixel_probe::channel_distance;
using pixel_probe::count_in;
using pixel_probe::count_near;

constexpr int kLayer = 10;
constexpr Bgr kWhite{255, 255, 255};

// A 4 m x 4 m grid of 0.4 m cells with a few V values at 10:00.
Memory small_memory() {
  Memory memory(Grid({0.0, 0.0}, 0.4, 10, 10), LayerKeying::kHourOfDay);
  memory.store(kLayer, {3, 4}, conditioning::CellState(100.0));
  memory.store(kLayer, {4, 5}, conditioning::CellState(51.0));
  memory.store(kLayer, {6, 5}, conditioning::CellState(30.0));
  memory.store(kLayer, {2, 2}, conditioning::CellState(24.99));
  return memory;
}

Eigen::Vector2d cell_centre(const Memory& memory, CellIndex cell) { return memory.grid().center(cell); }

Bgr pixel_at(const VMapPicture& picture, const Eigen::Vector2d& p_W) {
  const Eigen::Vector2i px = picture.transform.pixel_of(p_W);
  return picture.image.at(px.x(), px.y());
}

// The corridor of the thesis's second experiment: a hall, a wall with a doorway, the box in it.
sim::WorldConfig corridor_world() {
  sim::WorldConfig world;
  world.walls = {
      {{0.0, 0.0}, {4.0, 0.0}}, {{4.0, 0.0}, {4.0, 3.8}}, {{4.0, 3.8}, {0.0, 3.8}}, {{0.0, 3.8}, {0.0, 0.0}}};
  world.obstacles = {{{{0.0, 2.05}, {1.29, 2.05}, {1.29, 2.53}, {0.0, 2.53}}},
                     {{{2.61, 2.05}, {4.0, 2.05}, {4.0, 2.53}, {2.61, 2.53}}}};
  return world;
}

// The golden scene: every kind of thing a V-map draws, at a scale where V is printed in the cells.
VMapPicture render_golden_scene() {
  Memory memory(Grid({0.0, 0.0}, 0.4, 10, 10), LayerKeying::kHourOfDay);
  memory.store(kLayer, {3, 4}, conditioning::CellState(51.0));   // step 1 of trial 1: two hits
  memory.store(kLayer, {4, 5}, conditioning::CellState(24.99));  // step 3, after one pass (Fig 5.9)
  memory.store(kLayer, {6, 4}, conditioning::CellState(30.0));
  memory.store(kLayer, {6, 5}, conditioning::CellState(100.0));
  memory.store(kLayer, {5, 4}, conditioning::CellState(75.99));
  const sim::WorldConfig world = corridor_world();
  const std::vector<sim::BoxState> boxes = {{0, Pose2(1.95, 2.29, 0.0), {0.32, 0.48}}};
  const std::vector<sim::PersonState> people = {{1, {3.2, 3.1}, {0.0, 0.0}, 0.25}};
  const std::vector<Eigen::Vector2d> trail = {{1.95, 0.6}, {1.9, 1.2}, {1.7, 1.6}, {1.5, 1.75}};
  std::vector<EventMarker> events;
  for (int k = 0; k < conditioning::kEventTypeCount; ++k) {
    const EventType type = conditioning::kAllEventTypes[k];
    events.push_back(
        {type, conditioning::event_position(Pose2(0.5 + 0.55 * k, 0.5, deg_to_rad(90.0)), type, {})});
  }
  VMapScene scene(conditioning::layer_cost_map(memory, kLayer));
  scene.world = &world;
  scene.boxes = boxes;
  scene.people = people;
  scene.trail = trail;
  scene.robot = Pose2(1.5, 1.75, deg_to_rad(60.0));
  scene.events = events;
  scene.scenario_name = "corridor";
  VMapStyle style;
  style.pixels_per_metre = 80.0;
  return render_v_map(scene, style);
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The colour map starts and ends on viridis's published end colours.
TEST(ColorMap, EndsOnViridisAnchors) {
  EXPECT_EQ(viridis(0.0), (Bgr{84, 1, 68}));     // #440154
  EXPECT_EQ(viridis(1.0), (Bgr{37, 231, 253}));  // #FDE725
  EXPECT_EQ(v_color(100.0), (Bgr{37, 231, 253}));
  EXPECT_EQ(v_color(250.0), v_color(100.0));
  EXPECT_EQ(v_color(std::nan("")), v_color(0.0));
}

// Lightness rises with V across the whole map.
TEST(ColorMap, LumaIncreasesWithV) {
  for (int v = 1; v <= 100; ++v) EXPECT_GT(luma(v_color(v)), luma(v_color(v - 1))) << "V " << v;
}

// A cell with V = 100 shows the colour map's top colour at its centre (20 px cells: no value printed).
TEST(VMap, FullCellShowsTopColour) {
  const Memory memory = small_memory();
  VMapStyle style;
  style.pixels_per_metre = 50.0;
  const VMapPicture picture = render_v_map(VMapScene(conditioning::layer_cost_map(memory, kLayer)), style);
  EXPECT_EQ(pixel_at(picture, cell_centre(memory, {3, 4})), v_color(100.0));
}

// A cell with V = 0 is left clear: with no map it shows the white background.
TEST(VMap, EmptyCellShowsBackground) {
  const Memory memory = small_memory();
  const VMapPicture picture = render_v_map(VMapScene(conditioning::layer_cost_map(memory, kLayer)));
  EXPECT_EQ(pixel_at(picture, cell_centre(memory, {7, 7})), kWhite);
}

// A cell with V = 0 shows the map under it, exactly as with no V anywhere.
TEST(VMap, EmptyCellShowsUnderlay) {
  std::vector<Occupancy> cells(80 * 80, Occupancy::kFree);
  for (int j = 40; j < 80; ++j) {
    for (int i = 40; i < 80; ++i) cells[static_cast<std::size_t>(j) * 80 + i] = Occupancy::kUnknown;
  }
  const OccupancyGrid map(80, 80, 0.05, {0.0, 0.0}, cells);
  const Memory memory = small_memory();
  const Memory blank(memory.grid(), LayerKeying::kHourOfDay);
  VMapScene scene(conditioning::layer_cost_map(memory, kLayer));
  scene.map = &map;
  VMapScene blank_scene(conditioning::layer_cost_map(blank, kLayer));
  blank_scene.map = &map;
  const VMapPicture picture = render_v_map(scene);
  const VMapPicture reference = render_v_map(blank_scene);
  for (const CellIndex cell : {CellIndex{1, 1}, CellIndex{7, 7}, CellIndex{2, 6}}) {
    const Eigen::Vector2d centre = cell_centre(memory, cell);
    EXPECT_EQ(pixel_at(picture, centre), pixel_at(reference, centre)) << cell.x << ", " << cell.y;
  }
  EXPECT_NE(pixel_at(picture, cell_centre(memory, {7, 7})), pixel_at(picture, cell_centre(memory, {1, 1})));
}

// V is printed in cells at least 28 px wide, and not in smaller ones.
TEST(VMap, ValuesPrintedInLargeCellsOnly) {
  const Memory memory = small_memory();
  const auto dark_pixels_in_cell = [&](double pixels_per_metre) {
    VMapStyle style;
    style.pixels_per_metre = pixels_per_metre;
    const VMapPicture picture = render_v_map(VMapScene(conditioning::layer_cost_map(memory, kLayer)), style);
    const Eigen::Vector2d lo = memory.grid().origin() + 0.4 * Eigen::Vector2d(3, 4);
    const Eigen::Vector2i a = picture.transform.pixel_of(lo + Eigen::Vector2d(0.05, 0.35));
    const Eigen::Vector2i b = picture.transform.pixel_of(lo + Eigen::Vector2d(0.35, 0.05));
    int dark = 0;
    for (int y = a.y(); y <= b.y(); ++y) {
      for (int x = a.x(); x <= b.x(); ++x) dark += luma(picture.image.at(x, y)) < 80.0;
    }
    return dark;
  };
  EXPECT_GT(dark_pixels_in_cell(100.0), 10);  // 40 px cells: black "100" on yellow
  EXPECT_EQ(dark_pixels_in_cell(50.0), 0);    // 20 px cells
}

// The robot is a green disc where its pose says.
TEST(VMap, RobotDrawnGreenWhereItIs) {
  const Memory memory = small_memory();
  VMapScene scene(conditioning::layer_cost_map(memory, kLayer));
  scene.robot = Pose2(2.1, 1.0, 0.0);
  VMapStyle style;
  style.pixels_per_metre = 50.0;
  const VMapPicture picture = render_v_map(scene, style);
  // Half a radius beside the centre, off the heading line.
  const Eigen::Vector2d probe(2.1, 1.0 - 0.09);
  const Bgr c = pixel_at(picture, probe);
  EXPECT_GT(c.g, c.r + 60);
  EXPECT_GT(c.g, c.b + 60);
  EXPECT_EQ(pixel_at(render_v_map(VMapScene(conditioning::layer_cost_map(memory, kLayer)), style), probe),
            kWhite);
}

// A person present is a blue ring of its radius, the cell under its middle left in sight.
TEST(VMap, PersonDrawnAsRingOfItsRadius) {
  const Memory memory = small_memory();
  const Eigen::Vector2d c = cell_centre(memory, {3, 4});
  const std::vector<sim::PersonState> people = {{7, c, {0.0, 0.0}, 0.25}};
  VMapScene scene(conditioning::layer_cost_map(memory, kLayer));
  scene.people = people;
  VMapStyle style;
  style.pixels_per_metre = 50.0;
  const VMapPicture picture = render_v_map(scene, style);
  constexpr Bgr kPersonBlue{180, 90, 20};
  for (const Eigen::Vector2d& side : {Eigen::Vector2d(0.25, 0.0), Eigen::Vector2d(0.0, -0.25)}) {
    EXPECT_LE(channel_distance(pixel_at(picture, c + side), kPersonBlue), 40);
  }
  EXPECT_EQ(pixel_at(picture, c), v_color(100.0));
}

// A hazard is drawn in the hours of a run's day its window is open, and always for a memory drawn outside a
// run; a shut one leaves the floor as it is.
TEST(VMap, HazardDrawnOnlyWhileItsWindowIsOpen) {
  const Memory memory = small_memory();
  sim::WorldConfig world;
  sim::HazardConfig spill{"spill", {{0.5, 3.1}, {1.1, 3.1}, {1.1, 3.7}, {0.5, 3.7}}, {}};
  spill.window.from = 8 * kSecondsPerHour;
  spill.window.to = 9 * kSecondsPerHour;  // the map is of 10:00
  world.hazards.push_back(spill);
  VMapStyle style;
  style.pixels_per_metre = 50.0;
  const auto centre = [&](std::int64_t day) {
    VMapScene scene(conditioning::layer_cost_map(memory, kLayer));
    scene.world = &world;
    scene.day = day;
    return pixel_at(render_v_map(scene, style), {0.7, 3.3});  // off the grid lines
  };
  EXPECT_EQ(centre(0), kWhite);
  EXPECT_NE(centre(-1), kWhite);
  world.hazards[0].window.to = 11 * kSecondsPerHour;
  EXPECT_NE(centre(0), kWhite);
}

// A hazard's tint leaves a V cell under it its colour, which the colour bar reads, and tints the floor.
TEST(VMap, HazardTintLeavesVCellsTheirColour) {
  const Memory memory = small_memory();
  sim::WorldConfig world;
  // Over cell (3, 4), V = 100 (x 1.2 to 1.6, y 1.6 to 2.0), and the empty floor left of it.
  world.hazards.push_back({"stair", {{0.5, 1.5}, {1.7, 1.5}, {1.7, 2.1}, {0.5, 2.1}}, {}});
  VMapScene scene(conditioning::layer_cost_map(memory, kLayer));
  scene.world = &world;
  VMapStyle style;
  style.pixels_per_metre = 50.0;
  const VMapPicture picture = render_v_map(scene, style);
  EXPECT_EQ(pixel_at(picture, cell_centre(memory, {3, 4})), v_color(100.0));
  const Bgr floor = pixel_at(picture, {0.7, 1.7});
  EXPECT_NE(floor, kWhite);
  EXPECT_GT(floor.r, floor.b);  // red
}

// An event is marked at the position it is given: a hollow square of vermillion around it, and nowhere
// else.
TEST(VMap, EventMarkedAtItsPosition) {
  const Memory memory = small_memory();
  const std::vector<EventMarker> events = {{EventType::kHitFront, {1.25, 3.0}}};
  VMapScene scene(conditioning::layer_cost_map(memory, kLayer));
  scene.events = events;
  VMapStyle style;
  style.pixels_per_metre = 50.0;
  const VMapPicture picture = render_v_map(scene, style);
  const Eigen::Vector2i at = picture.transform.pixel_of({1.25, 3.0});
  constexpr Bgr kVermillion{0, 94, 213};
  int near = 0;
  int in_plot = 0;
  const PixelRect& plot = picture.plot;
  for (int y = plot.y; y < plot.y + plot.height; ++y) {
    for (int x = plot.x; x < plot.x + plot.width; ++x) {
      if (channel_distance(picture.image.at(x, y), kVermillion) > 30) continue;
      ++in_plot;
      near += std::abs(x - at.x()) <= 8 && std::abs(y - at.y()) <= 8;
    }
  }
  EXPECT_GT(near, 15);
  EXPECT_EQ(in_plot, near);
  EXPECT_EQ(pixel_at(picture, {1.25, 3.0}), kWhite);  // hollow: its middle shows what is under it
}

// The share of a cell's pixels [1] that show its colour exactly but for rounding, probed through the
// picture's transform: pixels whose centre lies inside the cell.
double share_showing(const VMapPicture& picture, const Memory& memory, CellIndex cell, Bgr colour) {
  const double size = memory.grid().cell_size();
  const Eigen::Vector2d lo = memory.grid().origin() + size * Eigen::Vector2d(cell.x, cell.y);
  const Eigen::Vector2i a = picture.transform.pixel_of({lo.x(), lo.y() + size});
  const Eigen::Vector2i b = picture.transform.pixel_of({lo.x() + size, lo.y()});
  int inside = 0;
  int showing = 0;
  for (int y = a.y(); y <= b.y(); ++y) {
    for (int x = a.x(); x <= b.x(); ++x) {
      const Eigen::Vector2d p = picture.transform.to_world({x + 0.5, y + 0.5});
      if (p.x() < lo.x() || p.x() >= lo.x() + size || p.y() < lo.y() || p.y() >= lo.y() + size) continue;
      ++inside;
      showing += channel_distance(picture.image.at(x, y), colour) <= 2;
    }
  }
  return inside == 0 ? 0.0 : static_cast<double>(showing) / inside;
}

// Every cell with V > 0 keeps its colour on a tenth of its pixels or more, under a trail that sweeps the
// whole grid and markers of every type on its middle, corners and edges: at a whole depot's scale (16 px
// cells) and at the corridor's (52 px cells, V printed).
TEST(VMap, BusyHourHidesNoCell) {
  Memory memory(Grid({0.0, 0.0}, 0.4, 10, 10), LayerKeying::kHourOfDay);
  std::vector<CellIndex> cells;
  for (int j = 1; j < 9; ++j) {
    for (int i = 1; i < 9; i += 1 + (j % 2)) {
      memory.store(kLayer, {i, j},
                   conditioning::CellState(2.0 + 98.0 * static_cast<double>(cells.size() % 13) / 12.0));
      cells.push_back({i, j});
    }
  }
  // Back and forth across the grid, a centimetre apart: wherever the robot can be, it has been.
  std::vector<Eigen::Vector2d> trail;
  for (int k = 0; k <= 400; ++k) {
    const double y = 0.01 * k;
    trail.emplace_back(k % 2 == 0 ? 0.0 : 4.0, y);
    trail.emplace_back(k % 2 == 0 ? 4.0 : 0.0, y);
  }
  std::vector<EventMarker> events;
  for (const CellIndex cell : cells) {
    const Eigen::Vector2d c = cell_centre(memory, cell);
    int k = 0;
    for (const double dx : {-0.18, 0.0, 0.18}) {
      for (const double dy : {-0.18, 0.0, 0.18}) {
        events.push_back(
            {conditioning::kAllEventTypes[k++ % conditioning::kEventTypeCount], c + Eigen::Vector2d(dx, dy)});
      }
    }
  }
  VMapScene scene(conditioning::layer_cost_map(memory, kLayer));
  scene.trail = trail;
  scene.events = events;
  for (const double pixels_per_metre : {41.0, 130.0}) {
    VMapStyle style;
    style.pixels_per_metre = pixels_per_metre;
    const VMapPicture picture = render_v_map(scene, style);
    for (const CellIndex cell : cells) {
      const Bgr colour = v_color(memory.find(kLayer, cell)->v);
      EXPECT_GE(share_showing(picture, memory, cell, colour), 0.1)
          << "cell " << cell.x << ", " << cell.y << " at " << pixels_per_metre << " px/m";
    }
  }
}

// The trail and the markers still show: the trail tints what it crosses, a marker's stroke keeps its
// colour.
TEST(VMap, TrailAndMarkersStillShowOverCells) {
  const Memory memory = small_memory();
  const Eigen::Vector2d c = cell_centre(memory, {3, 4});
  const std::vector<Eigen::Vector2d> trail = {c - Eigen::Vector2d(1.0, 0.0), c + Eigen::Vector2d(1.0, 0.0)};
  const std::vector<EventMarker> events = {{EventType::kHitFront, c + Eigen::Vector2d(0.0, 0.08)}};
  VMapScene scene(conditioning::layer_cost_map(memory, kLayer));
  scene.trail = trail;
  scene.events = events;
  VMapStyle style;
  style.pixels_per_metre = 100.0;
  const VMapPicture picture = render_v_map(scene, style);
  EXPECT_NE(pixel_at(picture, c), v_color(100.0));             // tinted by the trail
  EXPECT_GT(count_near(picture.image, {0, 94, 213}, 10), 20);  // the marker's vermillion stroke
}

// The colour bar runs from V = 0 at the bottom to 100 at the top, lighter and lighter.
TEST(VMap, ColourBarIsMonotone) {
  const Memory memory = small_memory();
  const VMapPicture picture = render_v_map(VMapScene(conditioning::layer_cost_map(memory, kLayer)));
  const PixelRect& bar = picture.colour_bar;
  ASSERT_GT(bar.height, 100);
  const int x = bar.x + bar.width / 2;
  EXPECT_EQ(picture.image.at(x, bar.y + bar.height - 1), v_color(0.0));
  EXPECT_EQ(picture.image.at(x, bar.y), v_color(100.0));
  for (int y = bar.y + bar.height - 2; y >= bar.y; --y) {
    EXPECT_GE(luma(picture.image.at(x, y)), luma(picture.image.at(x, y + 1))) << "row " << y;
  }
}

// A preview has no colour bar, and its legend lists what a scenario before its run shows: fewer rows than a
// run's map, which adds the trail, the person and the six events.
TEST(VMap, PreviewHasNoColourBarAndAShortLegend) {
  const Memory memory = small_memory();
  VMapScene scene(conditioning::layer_cost_map(memory, kLayer));
  const VMapPicture run_map = render_v_map(scene);
  scene.preview = true;
  const VMapPicture preview = render_v_map(scene);
  EXPECT_EQ(preview.colour_bar.width, 0);
  EXPECT_EQ(preview.colour_bar.height, 0);
  EXPECT_GT(run_map.colour_bar.height, 100);
  EXPECT_LT(preview.legend.height, run_map.legend.height / 2);
  EXPECT_EQ(preview.legend.y, preview.plot.y);  // at the top, where the colour bar would be
}

// On a plot narrower than the row under it (its scale bar and the grid's note), the colour bar and the
// legend stand right of that row, not over it.
TEST(VMap, NarrowPlotKeepsTheRowUnderItClearOfThePanel) {
  const Memory memory = small_memory();  // 4 m across
  VMapScene scene(conditioning::layer_cost_map(memory, kLayer));
  VMapStyle style;
  style.pixels_per_metre = 5.0;
  const VMapPicture picture = render_v_map(scene, style);
  ASSERT_LT(picture.plot.width, picture.scale_bar.width);
  EXPECT_EQ(picture.scale_bar.x, picture.plot.x);
  EXPECT_LT(picture.scale_bar.x + picture.scale_bar.width, picture.colour_bar.x);
  EXPECT_LT(picture.scale_bar.x + picture.scale_bar.width, picture.legend.x);
  scene.preview = true;
  const VMapPicture preview = render_v_map(scene, style);
  EXPECT_LT(preview.scale_bar.x + preview.scale_bar.width, preview.legend.x);
}

// A map's unknown cells get a legend row saying what they are, only where the view shows some; the
// legend's column widens to hold the longest meaning in full.
TEST(VMap, LegendExplainsUnknownCellsWhereTheViewShowsThem) {
  std::vector<Occupancy> cells(80 * 80, Occupancy::kFree);
  for (int j = 40; j < 80; ++j) {
    for (int i = 40; i < 80; ++i) cells[static_cast<std::size_t>(j) * 80 + i] = Occupancy::kUnknown;
  }
  sim::WorldConfig world;
  world.map = std::make_shared<const OccupancyGrid>(80, 80, 0.05, Eigen::Vector2d::Zero(), cells);
  sim::WorldConfig free_world;
  free_world.map = std::make_shared<const OccupancyGrid>(80, 80, 0.05, Eigen::Vector2d::Zero(),
                                                         std::vector<Occupancy>(80 * 80, Occupancy::kFree));
  const Memory memory = small_memory();
  const auto render = [&](const sim::WorldConfig& w, std::optional<Eigen::AlignedBox2d> view) {
    VMapScene scene(conditioning::layer_cost_map(memory, kLayer));
    scene.world = &w;
    VMapStyle style;
    style.pixels_per_metre = 50.0;
    style.view = view;
    return render_v_map(scene, style);
  };
  const VMapPicture without = render(free_world, std::nullopt);
  const VMapPicture with = render(world, std::nullopt);
  EXPECT_EQ(with.legend.height, without.legend.height + 22);  // one row
  // The row's icon, filled with the map's grey, under "wall, obstacle, map" (the row after the person's).
  const int icon_y = with.legend.y + 20 + 5 * 22 + 11;
  EXPECT_EQ(with.image.at(with.legend.x + 12, icon_y), (Bgr{205, 205, 205}));
  // A view of the free half only shows no unknown cell: no row.
  const VMapPicture free_half =
      render(world, Eigen::AlignedBox2d(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1.9, 1.9)));
  EXPECT_EQ(free_half.legend.height, without.legend.height);
  // "unknown, planner keeps out" is longer than the column's usual width.
  world.unknown_space = sim::UnknownSpace::kPlannerOnly;
  const VMapPicture planner_only = render(world, std::nullopt);
  EXPECT_GT(planner_only.legend.width, with.legend.width);
  EXPECT_LE(planner_only.legend.x + planner_only.legend.width, planner_only.image.width);
}

// The title area holds text.
TEST(VMap, TitleIsDrawn) {
  const Memory memory = small_memory();
  VMapScene scene(conditioning::layer_cost_map(memory, kLayer));
  scene.scenario_name = "corridor";
  const VMapPicture picture = render_v_map(scene);
  int ink = 0;
  for (int y = picture.title.y; y < picture.title.y + picture.title.height; ++y) {
    for (int x = picture.title.x; x < picture.title.x + picture.title.width; ++x) {
      ink += picture.image.at(x, y) != kWhite;
    }
  }
  EXPECT_GT(ink, 200);
}

// World to pixel and back is the identity; the view's top-left corner is the plot's top-left pixel.
TEST(VMap, TransformRoundTrips) {
  const Memory memory = small_memory();
  const VMapPicture picture = render_v_map(VMapScene(conditioning::layer_cost_map(memory, kLayer)));
  const Eigen::Vector2d p(1.234, 3.21);
  EXPECT_LT((picture.transform.to_world(picture.transform.to_pixel(p)) - p).norm(), 1e-12);
  const Eigen::AlignedBox2d& view = picture.transform.view();
  const Eigen::Vector2d corner(view.min().x() + 1e-9, view.max().y() - 1e-9);
  EXPECT_EQ(picture.transform.pixel_of(corner), Eigen::Vector2i(picture.plot.x, picture.plot.y));
}

// The automatic scale makes a 30 m map about 1500 px wide and a 4 m corridor about 800 px.
TEST(VMap, AutomaticScaleFitsDepotAndCorridor) {
  const Memory memory(Grid({0.0, 0.0}, 0.4, 76, 39), LayerKeying::kHourOfDay);
  sim::WorldConfig depot;
  depot.walls = {{{0.0, 0.0}, {30.2, 0.0}}, {{30.2, 0.0}, {30.2, 15.35}}};
  VMapScene scene(conditioning::layer_cost_map(memory, kLayer));
  scene.world = &depot;
  EXPECT_NEAR(render_v_map(scene).image.width, 1500, 100);
  const sim::WorldConfig corridor = corridor_world();
  scene.world = &corridor;
  EXPECT_NEAR(render_v_map(scene).image.width, 800, 100);
}

// The same scene gives the same pixels.
TEST(VMap, IsDeterministic) { EXPECT_EQ(render_golden_scene().image, render_golden_scene().image); }

// A scale that would make a huge picture is refused with a message saying so.
TEST(VMap, RefusesHugePictures) {
  const Memory memory = small_memory();
  VMapStyle style;
  style.pixels_per_metre = 1e5;
  EXPECT_THAT(
      [&] { render_v_map(VMapScene(conditioning::layer_cost_map(memory, kLayer)), style); },
      testing::ThrowsMessage<InputError>(testing::HasSubstr("choose a scale that gives 1 to 16384 px")));
}

// The golden scene matches tests/golden/render/v_map_corridor.png within a small tolerance (fonts and
// anti-aliasing may differ by a grey level between OpenCV builds). With GROUNDHOG_GOLDEN_OUT=DIR the test
// also writes its picture into DIR, for tools/update-goldens.sh to compare; it never writes the golden
// itself.
TEST(VMap, MatchesGolden) {
  const fs::path golden =
      fs::path(GROUNDHOG_SOURCE_DIR) / "tests" / "golden" / "render" / "v_map_corridor.png";
  const Image image = render_golden_scene().image;
  if (const char* out = std::getenv("GROUNDHOG_GOLDEN_OUT"); out != nullptr && *out != '\0')
    std::ofstream(fs::path(out) / golden.filename(), std::ios::binary) << encode_png(image);
  ASSERT_TRUE(fs::exists(golden)) << "no golden; tools/update-goldens.sh makes it";
  const Image expected = decode_png(read_bytes(golden), golden.string());
  ASSERT_EQ(image.width, expected.width);
  ASSERT_EQ(image.height, expected.height);
  double total = 0.0;
  int far = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Bgr a = image.at(x, y);
      const Bgr b = expected.at(x, y);
      total += std::abs(a.b - b.b) + std::abs(a.g - b.g) + std::abs(a.r - b.r);
      far += channel_distance(a, b) > 40;
    }
  }
  const double pixels = static_cast<double>(image.width) * image.height;
  EXPECT_LT(total / (3.0 * pixels), 1.0);
  EXPECT_LT(far / pixels, 0.005);
}

std::vector<DayRow> days(int count, int bumps_first) {
  std::vector<DayRow> rows;
  for (int d = 0; d < count; ++d) {
    rows.push_back({d, static_cast<Weekday>(d % kWeekdayCount), std::max(0, bumps_first - 2 * d), d % 2,
                    3 + std::min(d, 2), 5, 2 - std::min(d, 2)});
  }
  return rows;
}

// Pixels of the lines, solid and lightened for the baseline.
constexpr Bgr kBumps{0, 94, 213};
constexpr Bgr kBumpsBaseline{115, 166, 232};
constexpr Bgr kDangers{167, 121, 204};
constexpr Bgr kTimeouts{0, 159, 230};

const LearningCurvePanel& panel_named(const LearningCurvePicture& picture, const std::string& name) {
  for (const LearningCurvePanel& panel : picture.panels) {
    if (panel.name == name) return panel;
  }
  ADD_FAILURE() << "no panel " << name;
  return picture.panels.front();
}

// The rows of a panel's plot that hold a pixel near a colour: the first and the last, or -1, -1.
std::pair<int, int> rows_with(const Image& image, const PixelRect& plot, Bgr colour) {
  int top = -1;
  int bottom = -1;
  for (int y = plot.y + 1; y < plot.y + plot.height - 1; ++y) {
    for (int x = plot.x + 1; x < plot.x + plot.width - 1; ++x) {
      if (channel_distance(image.at(x, y), colour) > 10) continue;
      if (top < 0) top = y;
      bottom = y;
    }
  }
  return {top, bottom};
}

// One day, without and with a baseline.
TEST(LearningCurve, RendersOneDay) {
  const std::vector<DayRow> one = days(1, 4);
  const Image alone = render_learning_curve(one).image;
  EXPECT_EQ(alone.width, 960);
  EXPECT_EQ(alone.height, 760);
  EXPECT_GT(count_near(alone, kBumps, 10), 20);
  const Image both = render_learning_curve(one, days(1, 6)).image;
  EXPECT_GT(count_near(both, kBumpsBaseline, 10), count_near(alone, kBumpsBaseline, 10) + 20);
}

// Five days, without and with a baseline.
TEST(LearningCurve, RendersFiveDays) {
  const std::vector<DayRow> five = days(5, 8);
  const Image alone = render_learning_curve(five).image;
  EXPECT_GT(count_near(alone, kBumps, 10), 100);
  const Image both = render_learning_curve(five, days(5, 9)).image;
  EXPECT_GT(count_near(both, kBumpsBaseline, 10), count_near(alone, kBumpsBaseline, 10) + 100);
  EXPECT_NE(alone, both);
}

// The panels are stacked top to bottom, bumps, dangers, errands, over the same days, apart.
TEST(LearningCurve, StacksOnePanelPerKind) {
  const LearningCurvePicture picture = render_learning_curve(days(5, 8));
  ASSERT_EQ(picture.panels.size(), 3u);
  EXPECT_EQ(picture.panels[0].name, "bumps");
  EXPECT_EQ(picture.panels[1].name, "dangers");
  EXPECT_EQ(picture.panels[2].name, "errands");
  for (std::size_t k = 1; k < picture.panels.size(); ++k) {
    const PixelRect& above = picture.panels[k - 1].plot;
    const PixelRect& below = picture.panels[k].plot;
    EXPECT_EQ(below.x, above.x);
    EXPECT_EQ(below.width, above.width);
    EXPECT_GT(below.y, above.y + above.height);
    EXPECT_GT(below.height, 150);
  }
}

// Each panel has a scale of its own: bumps of 10 to 40 a day span most of their panel's height beside
// dangers a hundred times as many, and so do the dangers in theirs.
TEST(LearningCurve, EachPanelHasItsOwnScale) {
  std::vector<DayRow> rows;
  for (int d = 0; d < 4; ++d)
    rows.push_back({d, static_cast<Weekday>(d), 10 * (d + 1), 1000 * (d + 1), 40, 40, 0});
  const LearningCurvePicture picture = render_learning_curve(rows);
  for (const auto& [name, colour] : {std::pair{"bumps", kBumps}, std::pair{"dangers", kDangers}}) {
    const LearningCurvePanel& panel = panel_named(picture, name);
    const auto [top, bottom] = rows_with(picture.image, panel.plot, colour);
    ASSERT_GE(top, 0) << name;
    EXPECT_GT(bottom - top, 0.5 * panel.plot.height) << name;
  }
  EXPECT_EQ(panel_named(picture, "bumps").y_top, 50.0);
  EXPECT_EQ(panel_named(picture, "dangers").y_top, 5000.0);
}

// Time-outs are drawn in the errands panel, at their own count, and nowhere else.
TEST(LearningCurve, DrawsTimeouts) {
  std::vector<DayRow> rows = days(5, 8);
  const LearningCurvePicture picture = render_learning_curve(rows);
  const LearningCurvePanel& errands = panel_named(picture, "errands");
  EXPECT_GT(count_in(picture.image, errands.plot, kTimeouts), 100);
  EXPECT_EQ(count_in(picture.image, panel_named(picture, "bumps").plot, kTimeouts), 0);
  // 2, 1, 0, 0, 0 time-outs: the first day's marker in the upper half of a 0..5 panel, above the last's.
  const auto [top, bottom] = rows_with(picture.image, errands.plot, kTimeouts);
  EXPECT_LT(top, errands.plot.y + errands.plot.height * (1.0 - 2.0 / errands.y_top) + 6);
  EXPECT_GT(bottom, errands.plot.y + errands.plot.height - 12);
}

// All zeros and no days at all still give axes, not a collapsed range, in every panel.
TEST(LearningCurve, ZerosAndNothing) {
  std::vector<DayRow> zeros = days(3, 0);
  for (DayRow& row : zeros) row = {row.day, row.weekday, 0, 0, 0, 0, 0};
  const LearningCurvePicture picture = render_learning_curve(zeros);
  EXPECT_GT(count_near(picture.image, kBumps, 10), 20);
  for (const LearningCurvePanel& panel : picture.panels) {
    EXPECT_EQ(panel.y_top, 5.0) << panel.name;
    EXPECT_LT(panel.y_bottom, 0.0) << panel.name;
  }
  const LearningCurvePicture nothing = render_learning_curve({});
  EXPECT_FALSE(nothing.image.empty());
  EXPECT_EQ(nothing.panels.size(), 3u);
}

// A picture too small for its panels is refused.
TEST(LearningCurve, RefusesTinyPictures) {
  LearningCurveStyle style;
  style.width = 100;
  EXPECT_THAT([&] { render_learning_curve(days(2, 3), {}, style); },
              testing::ThrowsMessage<InputError>(testing::HasSubstr("100 x 760 px is too small")));
}

// PNG bytes decode to the same pixels.
TEST(Png, RoundTrips) {
  Image image(7, 5, {10, 20, 30});
  image.set(3, 2, {200, 100, 0});
  const std::string bytes = encode_png(image);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  EXPECT_EQ(decode_png(bytes, "memory"), image);
}

// Bytes that are no image give an error naming their source.
TEST(Png, RejectsGarbage) {
  EXPECT_THAT([] { decode_png("not a png", "x.png"); },
              testing::ThrowsMessage<InputError>(testing::StartsWith("x.png: not an image")));
}

// The time-lapse writer makes a non-empty .mp4, when this OpenCV can write mp4v at all.
TEST(TimeLapseWriter, WritesNonEmptyFile) {
  const fs::path path = fs::path(testing::TempDir()) / "groundhog_render_time_lapse.mp4";
  fs::remove(path);
  const Memory memory = small_memory();
  VMapStyle style;
  style.pixels_per_metre = 40.0;
  const VMapPicture first = render_v_map(VMapScene(conditioning::layer_cost_map(memory, kLayer)), style);
  TimeLapseWriter writer;
  if (!writer.open(path, first.image.width, first.image.height, 4.0)) {
    GTEST_SKIP() << "this OpenCV cannot write mp4v videos";
  }
  for (int layer = 8; layer < 12; ++layer)
    EXPECT_TRUE(
        writer.append(render_v_map(VMapScene(conditioning::layer_cost_map(memory, layer)), style).image));
  EXPECT_EQ(writer.frame_count(), 4);
  writer.close();
  EXPECT_FALSE(writer.is_open());
  EXPECT_GT(fs::file_size(path), 0u);
  fs::remove(path);
}

// A video that cannot be written reports it, and takes no frames.
TEST(TimeLapseWriter, FailsGracefully) {
  TimeLapseWriter writer;
  EXPECT_FALSE(writer.open(fs::path(testing::TempDir()) / "no such folder" / "v.mp4", 64, 48));
  EXPECT_FALSE(writer.is_open());
  EXPECT_FALSE(writer.append(Image(64, 48, kWhite)));
}

}  // namespace
}  // namespace groundhog::render
