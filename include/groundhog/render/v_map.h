#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <groundhog/conditioning/conditioning_config.h>
#include <groundhog/conditioning/cost_map.h>
#include <groundhog/conditioning/event.h>
#include <groundhog/core/occupancy_grid.h>
#include <groundhog/core/pose2.h>
#include <groundhog/core/week_time.h>
#include <groundhog/render/image.h>
#include <groundhog/render/v_map_frame.h>
#include <groundhog/render/view_transform.h>
#include <groundhog/sim/box_state.h>
#include <groundhog/sim/person_state.h>
#include <groundhog/sim/world_config.h>

namespace groundhog::render {

/// An event to mark: its type and where it is drawn [m].
struct EventMarker {
  conditioning::EventType type = conditioning::EventType::kHitFront;
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();
};

/// A text pinned to a point of the world: a place's name, a calendar object's window.
struct MapLabel {
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  ///< [m] where the dot goes; the text starts beside it
  std::string text;
};

/// What a V-map shows: a model's cost map (for the thesis's rule, one hour layer of the memory) over the
/// world, at one moment (the thesis's Fig 4.3). Apart from the map it only refers to what it shows: the
/// world, map and spans must outlive render_v_map().
struct VMapScene {
  explicit VMapScene(conditioning::CostMap shown) : v_map(std::move(shown)) {}

  conditioning::CostMap v_map;  ///< its grid is the conditioning grid drawn

  /// Walls, convex obstacles and hazards; its map is the underlay unless `map` is given. Optional.
  const sim::WorldConfig* world = nullptr;
  /// The static map drawn under everything (free white, unknown light grey, occupied dark grey). Optional.
  const OccupancyGrid* map = nullptr;

  /// The calendar objects present at that time: boxes (drawn outlined at their pose) and people (circles).
  std::span<const sim::BoxState> boxes;
  std::span<const sim::PersonState> people;

  /// The robot, drawn as a green disc with a line along its heading.
  std::optional<Pose2> robot;
  double robot_radius = 0.18;  ///< [m], the TurtleBot's 36 cm
  /// Where the robot has been, oldest first [m]: a polyline.
  std::span<const Eigen::Vector2d> trail;

  /// Routes to draw dashed (the crowds' walks) [m], each a polyline.
  std::span<const std::vector<Eigen::Vector2d>> routes;
  /// Texts pinned to points, drawn over everything.
  std::span<const MapLabel> labels;

  /// Events to mark, one marker shape and colour a type.
  std::span<const EventMarker> events;
  /// Its lambda_present is the top of the colour scale (100 by default).
  conditioning::ConditioningConfig conditioning;

  /// The title: "<scenario> - day <day + 1>, <weekday> <hour of the map>:00", unless `title` gives one.
  std::string title;
  std::string scenario_name;
  std::int64_t day = 0;  ///< 0-based index of the simulated weekday, as WeekTime::day; shown counted from 1;
                         ///< negative for a memory drawn outside a run (the title then gives only the hour)
  Weekday weekday = Weekday::kMonday;
  /// A scenario drawn before anything runs (`groundhog render --preview`): no colour bar and no count of
  /// cells with V, and a legend of what such a picture holds (the robot at its start, boxes, crowds' walks,
  /// walls, hazards), without trail or events.
  bool preview = false;
};

/// How a V-map is drawn.
struct VMapStyle {
  /// Scale [px/m]. 0 picks one: the map about kAutoMapWidth px across, kept within kAutoMinScale ..
  /// kAutoMaxScale, so that the 30 m depot comes out about 1500 px wide and a 4 m corridor about 800 px.
  double pixels_per_metre = 0.0;
  static constexpr double kAutoMapWidth = kVMapAutoWidth;     ///< [px]
  static constexpr double kAutoMinScale = kVMapAutoMinScale;  ///< [px/m]
  static constexpr double kAutoMaxScale = kVMapAutoMaxScale;  ///< [px/m]

  /// The world rectangle to draw [m]. Without it: the map, walls and obstacles, or the grid when there are
  /// none, with a few pixels of room around.
  std::optional<Eigen::AlignedBox2d> view;

  /// V is printed in each coloured cell at least this wide on screen [px].
  int min_cell_px_for_values = 28;
  bool show_values = true;
  bool show_grid_lines = true;
};

/// A rendered V-map and where its parts are, so that tests and tools can probe pixels.
struct VMapPicture {
  Image image;
  ViewTransform transform;  ///< world [m] to the image's pixel coordinates
  PixelRect plot;           ///< the map area
  PixelRect title;          ///< the title lines
  PixelRect colour_bar;     ///< the bar itself: V = top at its top row, 0 at its bottom row
  PixelRect legend;
  PixelRect scale_bar;  ///< the row under the plot: the scale bar, its length and the grid's note
};

/// Draws one hour layer of the memory: each cell coloured by V on viridis (cells with V = 0 left clear so
/// the map shows through), V printed in cells large enough, light grey grid lines, the world's walls,
/// obstacles and hazards, the boxes and people present, the trail, the event markers and the robot; with a
/// title, a colour bar, a legend and a scale bar. The same scene and style always give the same pixels.
VMapPicture render_v_map(const VMapScene& scene, const VMapStyle& style = {});

/// The scale render_v_map uses for a style and a world width [m] > 0 [px/m].
double v_map_scale(const VMapStyle& style, double world_width);

}  // namespace groundhog::render
