#include <algorithm>
#include <cstdint>
#include <memory>
#include <utility>

#include <groundhog/io/map_server.h>
#include <groundhog/io/trajectory_file.h>

#include "reader.h"

// The world section: the map, walls, furniture, and the calendar's boxes, hazards and crowds.
namespace groundhog::scenario::detail {

using io::StrictNode;

namespace {

// How many of each a world may have: far more than a building holds, far less than would take the
// machine's memory or an hour to load; each is documented in docs/scenarios.md.
constexpr std::size_t kMaxWalls = 10'000;
constexpr std::size_t kMaxObstacles = 10'000;
constexpr std::size_t kMaxBoxes = 1'000;
constexpr std::size_t kMaxHazards = 1'000;
constexpr std::size_t kMaxCrowds = 100;
constexpr std::size_t kMaxReplays = 100;

}  // namespace

void Reader::read_window(const StrictNode& node, CalendarWindow& window) {
  origins_.section(window, node);
  if (auto days = node.optional("days")) {
    window.weekdays.fill(false);
    for (const StrictNode& day : days->items(1, kWeekdayCount)) {
      bool& open = window.weekdays[static_cast<int>(read_weekday(day))];
      if (open) day.fail(day.node().Scalar() + " is given twice");
      open = true;
    }
  }
  if (auto from = node.optional("from")) window.from = from->as_time_of_day();
  if (auto to = node.optional("to")) window.to = to->as_time_of_day();
  // "from < to" is the window's own rule; it is told at the window.
  origins_.field(window.to, node);
  if (auto weeks = node.optional("weeks")) {
    const std::vector<StrictNode> items = weeks->items(1, static_cast<std::size_t>(kMaxCalendarWeek));
    window.weeks.resize(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) whole(items[i], window.weeks[i]);
    origins_.field(window.weeks, *weeks);
  }
  // Calendar days as the file counts them, from 1, checked by the window.
  for (const auto& [key, day] :
       {std::pair{"first_day", &window.first_day}, std::pair{"last_day", &window.last_day}}) {
    if (auto given = node.optional(key)) {
      *day = given->as_int(INT64_MIN, INT64_MAX);
      origins_.field(*day, *given);
    }
  }
  node.finish();
}

void Reader::read_world(const StrictNode& node, sim::WorldConfig& world) {
  origins_.section(world, node);
  if (auto map = node.optional("map")) {
    world.map = std::make_shared<const OccupancyGrid>(io::load_map_server(resolve(*map)));
    origins_.field(world.map, *map);
  }
  if (auto unknown = node.optional("unknown_space")) {
    world.unknown_space =
        unknown->as_choice<sim::UnknownSpace>({{"solid", sim::UnknownSpace::kSolid},
                                               {"free", sim::UnknownSpace::kFree},
                                               {"planner_only", sim::UnknownSpace::kPlannerOnly}});
  }
  flag(node, "skip_free_steps", world.skip_free_steps);
  whole(node, "free_run_steps", world.free_run_steps);
  flag(node, "lazy_map_fixtures", world.lazy_map_fixtures);
  if (auto walls = node.optional("walls")) {
    const std::vector<StrictNode> items = walls->items(0, kMaxWalls);
    world.walls.resize(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::vector<StrictNode> ends = items[i].items(2, 2);
      point(ends[0], world.walls[i].a);
      point(ends[1], world.walls[i].b);
      origins_.field(world.walls[i], items[i]);
    }
  }
  if (auto obstacles = node.optional("obstacles")) {
    const std::vector<StrictNode> items = obstacles->items(0, kMaxObstacles);
    world.obstacles.resize(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) read_convex(items[i], world.obstacles[i]);
  }
  if (auto boxes = node.optional("boxes")) {
    const std::vector<StrictNode> items = boxes->items(0, kMaxBoxes);
    world.boxes.resize(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) read_box(items[i], world.boxes[i]);
  }
  if (auto hazards = node.optional("hazards")) {
    const std::vector<StrictNode> items = hazards->items(0, kMaxHazards);
    world.hazards.resize(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
      sim::HazardConfig& h = world.hazards[i];
      h.name = items[i].get("name", std::string("hazard"));
      origins_.section(h, items[i]);
      points(items[i]["polygon"], 3, 1000, h.polygon);
      origins_.field(h.polygon, items[i]["polygon"]);
      if (auto window = items[i].optional("window")) read_window(*window, h.window);
      items[i].finish();
    }
  }
  if (auto crowds = node.optional("crowds")) {
    const std::vector<StrictNode> items = crowds->items(0, kMaxCrowds);
    world.crowd_flows.resize(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) read_flow(items[i], world.crowd_flows[i]);
  }
  if (auto replays = node.optional("replays")) {
    const std::vector<StrictNode> items = replays->items(0, kMaxReplays);
    world.crowd_replays.resize(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) read_replay(items[i], world.crowd_replays[i]);
  }
  node.finish();
}

// Any winding: Box2D wants counter-clockwise corners, and the file need not care.
void Reader::read_convex(const StrictNode& node, sim::ConvexObstacle& obstacle) {
  std::vector<Eigen::Vector2d>& v = obstacle.vertices;
  points(node, 3, sim::kMaxPolygonVertices, v);
  double twice_area = 0.0;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
    twice_area += v[j].x() * v[i].y() - v[i].x() * v[j].y();
  if (twice_area < 0.0) std::reverse(v.begin(), v.end());
  origins_.field(obstacle.vertices, node);
}

void Reader::read_box(const StrictNode& node, sim::BoxConfig& box) {
  origins_.section(box, node);
  box.name = node.get("name", std::string("box"));
  if (auto size = node.optional("size")) {
    box.size = size->as_vec2();
    origins_.field(box.size, *size);
  }
  const auto at = node.optional("pose");
  const auto placements = node.optional("placements");
  if (at && placements) node.fail("give either pose or placements, not both");
  if (at) pose(*at, box.placements.emplace_back(Pose2()).value());
  if (placements) {
    // An empty item (~) is a turn when the box is away.
    const std::vector<StrictNode> items = placements->items(1, 10'000);
    box.placements.resize(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (!items[i].node().IsNull()) pose(items[i], box.placements[i].emplace());
    }
  }
  if (box.placements.empty()) node.fail("missing required key 'pose' (or 'placements')");
  origins_.field(box.placements, at ? *at : *placements);
  if (auto window = node.optional("window")) read_window(*window, box.window);
  box.advance_on = node.get("advance_on", std::string());
  if (node.has("advance_on")) origins_.field(box.advance_on, node["advance_on"]);
  node.finish();
}

void Reader::read_flow(const StrictNode& node, sim::CrowdFlowConfig& flow) {
  origins_.section(flow, node);
  points(node["route"], 2, 1000, flow.route);
  origins_.field(flow.route, node["route"]);
  if (auto window = node.optional("window")) read_window(*window, flow.window);
  if (auto per_minute = node.optional("per_minute")) {
    if (per_minute->is_map()) {
      // A rate for each weekday named; a weekday left out has none.
      for (int d = 0; d < kWeekdayCount; ++d) {
        double& rate = flow.spawn_rate[static_cast<std::size_t>(d)];
        rate = 0.0;
        if (auto given = per_minute->optional(std::string(weekday_name(static_cast<Weekday>(d))))) {
          rate = given->as_double() / 60.0;
          origins_.field(rate, *given);
        }
      }
      per_minute->finish();
    } else {
      flow.spawn_rate.fill(per_minute->as_double() / 60.0);
      for (const double& rate : flow.spawn_rate) origins_.field(rate, *per_minute);
    }
    origins_.field(flow.spawn_rate, *per_minute);
  }
  number(node, "speed", flow.speed_mean);
  number(node, "speed_sd", flow.speed_spread);
  number(node, "lateral_spread", flow.lateral_spread);
  number(node, "radius", flow.radius);
  flow.name = node.get("name", std::string());
  node.finish();
}

void Reader::read_replay(const StrictNode& node, sim::CrowdReplayConfig& replay) {
  origins_.section(replay, node);
  io::TrajectoryTiming timing;
  whole(node, "frame_step", timing.frame_step);
  number(node, "frame_period", timing.frame_period);
  // The recording is read with its timing: check that first.
  if (const ConfigProblem problem = io::find_problem(timing)) origins_.fail(problem, node);
  replay.tracks = io::load_trajectories(resolve(node["file"]), timing);
  origins_.field(replay.tracks, node["file"]);
  if (auto offset = node.optional("offset")) point(*offset, replay.offset);
  degrees(node, "rotation_deg", replay.rotation);
  number(node, "scale", replay.scale);
  if (auto window = node.optional("window")) read_window(*window, replay.window);
  if (auto region = node.optional("region")) {
    replay.region_min = (*region)["min"].as_vec2();
    replay.region_max = (*region)["max"].as_vec2();
    origins_.field(replay.region_min, *region);
    region->finish();
  }
  number(node, "radius", replay.radius);
  replay.name = node.get("name", std::string());
  node.finish();
}

}  // namespace groundhog::scenario::detail
