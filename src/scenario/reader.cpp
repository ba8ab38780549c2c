#include "reader.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include <groundhog/core/input_error.h>
#include <groundhog/core/week_time.h>
#include <groundhog/io/map_server.h>
#include <groundhog/io/text_format.h>
#include <groundhog/io/trajectory_file.h>
#include <groundhog/planning/grid_planner.h>

namespace groundhog::scenario::detail {
namespace {

using conditioning::EventType;
using io::StrictNode;

// Grid sides beyond this many cells are refused before the grid is built: its sides are 32-bit.
constexpr std::int64_t kMaxGridCellsPerSide = 1'000'000;
// Errands a day, from all the entries together: a day has 86400 seconds.
constexpr std::size_t kMaxErrandsPerDay = 10'000;
constexpr std::size_t kMaxPlaces = 10'000;

void check_name(const StrictNode& node, const std::string& name) {
  if (const std::string problem = folder_name_problem(name); !problem.empty()) node.fail(problem);
}

// Everything the robot can reach or sense: the map, walls, obstacles, boxes, hazards, places.
Eigen::AlignedBox2d world_bounds(const Scenario& s) {
  const sim::WorldConfig& w = s.run.sim.world;
  Eigen::AlignedBox2d box(s.run.sim.robot.start.p_W);
  if (w.map) {
    box.extend(w.map->origin());
    box.extend(w.map->origin() + w.map->size());
  }
  for (const auto& wall : w.walls) box.extend(wall.a).extend(wall.b);
  for (const auto& obstacle : w.obstacles) {
    for (const auto& v : obstacle.vertices) box.extend(v);
  }
  for (const auto& b : w.boxes) {
    for (const auto& p : b.placements) {
      if (p) box.extend(p->p_W);
    }
  }
  for (const auto& h : w.hazards) {
    for (const auto& v : h.polygon) box.extend(v);
  }
  for (const auto& [name, pose] : s.places) box.extend(pose.p_W);
  // What lies beyond is refused by the checks, which run once the grid is made: let them say where.
  const Eigen::AlignedBox2d world(Eigen::Vector2d::Constant(-sim::kMaxCoordinate),
                                  Eigen::Vector2d::Constant(sim::kMaxCoordinate));
  return box.intersection(world).isEmpty() ? world : box.intersection(world);
}

// Cells of `cell` metres aligned on multiples of the cell size from the world frame's origin, covering the
// world and an event's distance around it; none when that takes more cells a side than a grid may have.
std::optional<conditioning::Grid> default_grid(const Scenario& s, double cell = 0.4) {
  const Eigen::AlignedBox2d bounds = world_bounds(s);
  const double margin = s.run.conditioning.event_distance;
  const Eigen::Vector2d lo = bounds.min().array() - margin;
  const Eigen::Vector2d hi = bounds.max().array() + margin;
  const Eigen::Vector2d origin = (lo / cell).array().floor() * cell;
  const Eigen::Vector2d cells = ((hi - origin) / cell).array().ceil().max(1.0);
  if (!(cells.maxCoeff() <= kMaxGridCellsPerSide)) return std::nullopt;
  return conditioning::Grid(origin, cell, static_cast<std::int32_t>(cells.x()),
                            static_cast<std::int32_t>(cells.y()));
}

// Why default_grid gave none.
std::string too_large_for(double cell) {
  return "the world is too large for a conditioning grid of " + io::format_number(cell) +
         " m cells (at most " + std::to_string(kMaxGridCellsPerSide) +
         " a side): give conditioning.grid a larger cell_size, or its origin and size";
}

}  // namespace

Weekday read_weekday(const StrictNode& node) {
  const std::optional<Weekday> day = parse_weekday(node.as_string());
  if (!day)
    node.fail("must be a weekday Mon..Fri (the robot does not work weekends), not '" + node.as_string() +
              "'");
  return *day;
}

Scenario Reader::read(const StrictNode& root) {
  Scenario s;
  mission::RunConfig& run = s.run;
  s.file = file_;
  if (!root.has("robot") && root.has("scenarios")) {
    root.fail(
        "missing required key 'robot': this is a comparison or sweep file (it lists `scenarios`), "
        "not a scenario; give it to `groundhog compare` or `groundhog sweep` (docs/evaluation.md)");
  }
  s.name = root.get("name", file_.stem().string());
  if (root.has("name")) check_name(root["name"], s.name);
  if (auto section = root.optional("run")) read_run(*section, run);
  if (auto seed = root.optional("seed")) run.seed = static_cast<std::uint64_t>(seed->as_int(0, kMaxSeed));
  if (auto world = root.optional("world")) read_world(*world, run.sim.world);
  read_robot(root["robot"], run.sim.robot);
  if (auto sensors = root.optional("sensors")) read_sensors(*sensors, run.sim.robot);
  if (auto interpreter = root.optional("interpreter")) read_interpreter(*interpreter, run.sim.interpreter);
  if (auto reflexes = root.optional("reflexes")) read_reflexes(*reflexes, run.sim.reflexes);
  number(root, "time_step", run.sim.time_step);
  if (auto places = root.optional("places")) read_places(*places, s.places);
  run.missions.dock = run.sim.robot.start;
  if (auto missions = root.optional("missions")) read_missions(*missions, s);
  if (auto planner = root.optional("planner")) read_planner(*planner, run.planner);
  // The follower drives no faster than the robot can, unless told to.
  run.follower.max_speed = std::min(run.follower.max_speed, run.sim.robot.drive.max_speed);
  run.follower.max_turn_rate = std::min(run.follower.max_turn_rate, run.sim.robot.drive.max_turn_rate);
  if (auto follower = root.optional("follower")) read_follower(*follower, run.follower);
  if (auto pictures = root.optional("pictures")) read_pictures(*pictures, s.pictures);
  if (auto outputs = root.optional("outputs")) read_outputs(*outputs, s.outputs);
  const std::optional<StrictNode> learning = root.optional("learning");
  if (learning) read_learning(*learning, run.learning);
  const std::optional<StrictNode> conditioning = root.optional("conditioning");
  if (conditioning) read_conditioning(*conditioning, run, learning && learning->has("model"));
  if (conditioning && conditioning->has("grid")) {
    run.grid = read_grid((*conditioning)["grid"], s);
  } else if (const auto grid = default_grid(s)) {
    run.grid = *grid;
  } else {
    root.fail(too_large_for(0.4));
  }
  if (conditioning) conditioning->finish();
  root.finish();
  ConfigCheck places;
  for (const auto& [name, pose] : s.places) sim::check_within_world(places, pose.p_W, "places." + name);
  if (places.failed()) origins_.fail(places.problem(), root);
  if (const ConfigProblem problem = mission::find_problem(run)) origins_.fail(problem, root);
  // Each day of the run begins at run.start.time: what the file has due before it would never run.
  ConfigCheck due;
  const std::string begins = " is before each day of the run begins (run.start.time " +
                             time_of_day_text(run.start_time) + "): it would never run";
  for (std::size_t i = 0; i < run.missions.errands.size(); ++i) {
    const mission::Errand& e = run.missions.errands[i];
    due.that(e.start >= run.start_time, &e.start, "missions.errands[" + std::to_string(i) + "].at",
             "the errand to " + e.place + " at " + time_of_day_text(e.start) + begins);
  }
  if (!run.missions.route.empty()) {
    due.that(run.missions.route_start >= run.start_time, &run.missions.route_start, "missions.route.start",
             "the route's start " + time_of_day_text(run.missions.route_start) + begins);
  }
  if (due.failed()) origins_.fail(due.problem(), root);
  // Once the world is known sound: a place the robot cannot stand on, or off the planner's grid, is a trip
  // that ends no_path.
  const Eigen::AlignedBox2d bounds = mission::planning_bounds(run);
  const planning::GridPlanner planner(run.sim.world, bounds, run.sim.robot.radius, run.planner);
  const auto on_grid = [&](const Pose2& pose, const std::string& key) {
    if (planner.cell_of(pose.p_W)) return;
    char off[256];
    std::snprintf(
        off, sizeof off,
        "lies off the planner's grid (x %g to %g m, y %g to %g m, over the conditioning grid and any "
        "map), where no path reaches",
        bounds.min().x(), bounds.max().x(), bounds.min().y(), bounds.max().y());
    places.that(false, &pose, key, off);
  };
  on_grid(run.sim.robot.start, "robot.start");
  for (const auto& [name, pose] : s.places) {
    const std::string blocked = sim::what_blocks(run.sim.world, pose.p_W, run.sim.robot.radius);
    places.that(blocked.empty(), &pose, "places." + name, blocked);
    on_grid(pose, "places." + name);
  }
  if (places.failed()) origins_.fail(places.problem(), root);
  // With each place on the grid and clear of the walls: one the planner's inflation covers, or that the
  // static world shuts off from the robot's start, is a trip that ends goal_blocked or no_path every time.
  const planning::Reach reached =
      s.places.empty() ? planning::Reach() : planner.reachable_from(run.sim.robot.start.p_W);
  // The sum without its rounding error ("0.23", not "0.22999999999999998").
  const std::string inflation = shortest_text(std::round(planner.inflation_radius() * 1e9) / 1e9) +
                                " m (robot.radius " + shortest_text(run.sim.robot.radius) +
                                " + planner.inflation_margin " + shortest_text(run.planner.inflation_margin) +
                                ")";
  // Without places there are no trips to plan.
  places.that(s.places.empty() || !reached.empty(), &run.sim.robot.start, "robot.start",
              "no plan to the places can start here: its cell on the planner's grid is blocked and no free "
              "cell lies within " +
                  inflation);
  if (places.failed()) origins_.fail(places.problem(), root);
  // The planner's cell of a pose on its grid.
  const auto cell_of = [&](const Pose2& pose) { return *planner.cell_of(pose.p_W); };
  const auto blocked = [&](const Eigen::Vector2i& cell) { return planner.blocked(cell.x(), cell.y()); };
  const std::string within = "lies within " + inflation +
                             " of a wall, an obstacle, the map's occupied cells or the planner grid's edge, "
                             "where that grid is blocked: ";
  // Without a dock of its own the robot's start is the dock, where every errand ends.
  if (!s.places.contains(run.missions.dock_place) && !run.missions.errands.empty()) {
    places.that(!blocked(cell_of(run.sim.robot.start)), &run.sim.robot.start, "robot.start",
                "is the dock (no place is named dock) and " + within +
                    "no errand could end back here (move it farther away, name a dock among the places, or "
                    "lower planner.inflation_margin)");
  }
  for (const auto& [name, pose] : s.places) {
    const Eigen::Vector2i cell = cell_of(pose);
    if (blocked(cell)) {
      places.that(false, &pose, "places." + name,
                  within + "no plan can end here (move it farther away, or lower planner.inflation_margin)");
    } else {
      places.that(reached.contains(cell.x(), cell.y()), &pose, "places." + name,
                  "cannot be reached from robot.start: the walls, obstacles and the map's occupied cells, "
                  "kept " +
                      inflation + " clear, shut it off");
    }
  }
  if (places.failed()) origins_.fail(places.problem(), root);
  if (const ConfigProblem problem = find_problem(s.pictures, run.days, run.sim.world, run.grid))
    origins_.fail(std::move(ConfigCheck().part(problem, "pictures")).problem(), root);
  return s;
}

// The file a node names, relative to the scenario's folder; the tree is given the absolute path, so that the
// resolved scenario written beside a run's outputs reads the same files from there.
std::filesystem::path Reader::resolve(const StrictNode& node) const {
  const std::filesystem::path path = node.as_string();
  const std::filesystem::path resolved = path.is_absolute() ? path : folder_ / path;
  // Without throwing: a name too long or a folder that cannot be searched is bad input too.
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(resolved, error);
  if (!std::filesystem::exists(status)) {
    const bool missing = !error || error == std::errc::no_such_file_or_directory;
    node.fail((missing ? "file not found: " : "cannot read ") + path.string() +
              (path.is_absolute() ? "" : " (relative to the scenario's folder)") +
              (missing ? "" : ": " + error.message()));
  }
  if (!std::filesystem::is_regular_file(status)) node.fail("not a regular file: " + path.string());
  YAML::Node in_tree = node.node();  // a handle into the tree: assigning writes through it
  in_tree = std::filesystem::absolute(resolved).lexically_normal().string();
  return resolved;
}

void Reader::number(const StrictNode& parent, const std::string& key, double& field) {
  if (auto node = parent.optional(key)) {
    field = node->as_double();
    origins_.field(field, *node);
  }
}

void Reader::degrees(const StrictNode& parent, const std::string& key, double& field) {
  if (auto node = parent.optional(key)) {
    field = deg_to_rad(node->as_double());
    origins_.field(field, *node);
  }
}

void Reader::whole(const StrictNode& node, int& field) {
  // Beyond an int the value is held at its end, so that the module's check tells its own range.
  field = static_cast<int>(node.as_int_clamped(INT_MIN, INT_MAX));
  origins_.field(field, node);
}

void Reader::whole(const StrictNode& parent, const std::string& key, int& field) {
  if (auto node = parent.optional(key)) whole(*node, field);
}

void Reader::flag(const StrictNode& parent, const std::string& key, bool& field) {
  if (auto node = parent.optional(key)) {
    field = node->as_bool();
    origins_.field(field, *node);
  }
}

// [x, y], each coordinate noted on its own: the world's bounds are checked per axis.
void Reader::point(const StrictNode& node, Eigen::Vector2d& p) {
  p = node.as_vec2();
  const std::vector<StrictNode> xy = node.items();
  origins_.field(p.x(), xy[0]);
  origins_.field(p.y(), xy[1]);
}

void Reader::points(const StrictNode& node, std::size_t min, std::size_t max,
                    std::vector<Eigen::Vector2d>& out) {
  const std::vector<StrictNode> items = node.items(min, max);
  out.resize(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) point(items[i], out[i]);
}

// [x, y] or [x, y, heading_deg]; a heading is within a turn either way before it is wrapped.
void Reader::pose(const StrictNode& node, Pose2& p) {
  if (!node.is_sequence() || node.node().size() < 2 || node.node().size() > 3) {
    node.fail("must be a pose [x, y] or [x, y, heading_deg]");
  }
  const std::vector<StrictNode> v = node.items();
  const double heading = v.size() == 3 ? deg_to_rad(v[2].as_double(-360.0, 360.0)) : 0.0;
  p = Pose2(v[0].as_double(), v[1].as_double(), wrap_angle(heading));
  origins_.field(p, node);  // where the pose stands is checked as a whole
  origins_.field(p.p_W.x(), v[0]);
  origins_.field(p.p_W.y(), v[1]);
}

void Reader::read_run(const StrictNode& node, mission::RunConfig& run) {
  origins_.section(run, node);
  if (auto start = node.optional("start")) {
    if (auto day = start->optional("weekday")) run.start_weekday = read_weekday(*day);
    if (auto day = start->optional("day")) {
      run.first_day = day->as_int(1, mission::kMaxDays) - 1;  // the file counts days from 1
      origins_.field(run.first_day, *day);
    }
    if (auto time = start->optional("time")) {
      run.start_time = time->as_time_of_day();  // 24:00 is refused by the run's check, at this line
      origins_.field(run.start_time, *time);
    }
    start->finish();
  }
  whole(node, "days", run.days);
  node.finish();
}

void Reader::read_robot(const StrictNode& node, sim::RobotConfig& robot) {
  origins_.section(robot, node);
  pose(node["start"], robot.start);
  number(node, "radius", robot.radius);
  number(node, "mass", robot.mass);
  sim::DriveLimits& d = robot.drive;
  number(node, "max_speed", d.max_speed);
  degrees(node, "max_turn_rate_deg", d.max_turn_rate);
  number(node, "max_accel", d.max_accel);
  degrees(node, "max_turn_accel_deg", d.max_turn_accel);
  number(node, "wheel_separation", d.wheel_separation);
  if (auto bumpers = node.optional("bumpers")) {
    origins_.section(robot.bumpers, *bumpers);
    degrees(*bumpers, "front_half_width_deg", robot.bumpers.front_half_width);
    degrees(*bumpers, "side_limit_deg", robot.bumpers.side_limit);
    bumpers->finish();
  }
  if (auto noise = node.optional("odometry_noise")) {
    origins_.section(robot.odometry, *noise);
    number(*noise, "translation", robot.odometry.translation);
    number(*noise, "rotation", robot.odometry.rotation);
    noise->finish();
  }
  node.finish();
}

void Reader::read_sensors(const StrictNode& node, sim::RobotConfig& robot) {
  if (auto depth = node.optional("depth")) {
    sim::DepthConfig& d = robot.depth;
    origins_.section(d, *depth);
    degrees(*depth, "fov_deg", d.field_of_view);
    whole(*depth, "rays", d.rays);
    number(*depth, "min_range", d.min_range);
    number(*depth, "max_range", d.max_range);
    number(*depth, "rate", d.rate);
    if (auto mount = depth->optional("mount")) point(*mount, d.mount);
    depth->finish();
  }
  node.finish();
}

void Reader::read_interpreter(const StrictNode& node, sim::InterpreterConfig& c) {
  origins_.section(c, node);
  flag(node, "approach_events", c.approach_events);
  flag(node, "approached_events", c.approached_events);
  whole(node, "consecutive_scans", c.consecutive_scans);
  number(node, "approach_distance", c.approach_distance);
  number(node, "approach_min_speed", c.approach_min_speed);
  number(node, "approach_tolerance", c.approach_tolerance);
  number(node, "approached_distance", c.approached_distance);
  number(node, "approached_margin", c.approached_margin);
  number(node, "rearm_time", c.rearm_time);
  number(node, "bump_rearm_time", c.bump_rearm_time);
  degrees(node, "max_turn_rate_deg", c.max_turn_rate);
  number(node, "max_jump", c.max_jump);
  degrees(node, "ahead_half_angle_deg", c.ahead_half_angle);
  flag(node, "ignore_mapped", c.ignore_mapped);
  number(node, "mapped_tolerance", c.mapped_tolerance);
  node.finish();
}

void Reader::read_reflexes(const StrictNode& node, sim::ReflexConfig& c) {
  origins_.section(c, node);
  number(node, "back_off_distance", c.back_off_distance);
  number(node, "danger_back_off_distance", c.danger_back_off_distance);
  number(node, "back_off_speed", c.back_off_speed);
  degrees(node, "turn_angle_deg", c.turn_angle);
  degrees(node, "turn_rate_deg", c.turn_rate);
  number(node, "slow_distance", c.slow_distance);
  number(node, "stop_distance", c.stop_distance);
  number(node, "creep_speed", c.creep_speed);
  number(node, "timeout", c.timeout);
  node.finish();
}

void Reader::read_places(const StrictNode& node, std::map<std::string, Pose2>& places) {
  if (!node.is_map()) node.fail("must be a mapping of names to poses [x, y, heading_deg]");
  if (node.node().size() > kMaxPlaces) {
    node.fail("at most " + std::to_string(kMaxPlaces) + " places, not " + std::to_string(node.node().size()));
  }
  for (const auto& item : node.node()) {
    const std::string name = item.first.Scalar();
    pose(node[name], places[name]);
  }
}

namespace {

const Pose2& place(const StrictNode& node, const Scenario& s) {
  const std::string name = node.as_string();
  const auto it = s.places.find(name);
  if (it == s.places.end()) {
    std::string known;
    for (const auto& [n, pose] : s.places) known += (known.empty() ? "" : ", ") + n;
    node.fail("unknown place '" + name + "' (places: " + (known.empty() ? "none" : known) + ")");
  }
  return it->second;
}

}  // namespace

void Reader::read_missions(const StrictNode& node, Scenario& s) {
  mission::MissionConfig& m = s.run.missions;
  origins_.section(m, node);
  if (auto dock = node.optional("dock")) {
    m.dock_place = dock->as_string();
    m.dock = place(*dock, s);
  } else if (const auto it = s.places.find("dock"); it != s.places.end()) {
    m.dock = it->second;
  }
  number(node, "timeout", m.errand_timeout);
  number(node, "stuck_window", m.stuck_window);
  number(node, "stuck_distance", m.stuck_distance);
  whole(node, "hurt_repeatedly", m.hurt_repeatedly);
  flag(node, "give_up_when_hurt", m.give_up_when_hurt);
  number(node, "replan_hysteresis", m.replan_hysteresis);
  if (auto errands = node.optional("errands")) {
    std::vector<std::pair<mission::Errand, StrictNode>> read;
    for (const StrictNode& errand : errands->items(0, kMaxErrandsPerDay)) {
      read_errand(errand, s, read);
      // At each entry, so that a short file of many periodic entries cannot make a huge list.
      if (read.size() > kMaxErrandsPerDay) {
        errands->fail("more than " + std::to_string(kMaxErrandsPerDay) +
                      " errands a day, the most there may be");
      }
    }
    std::stable_sort(read.begin(), read.end(),
                     [](const auto& a, const auto& b) { return a.first.start < b.first.start; });
    for (auto& entry : read) m.errands.push_back(std::move(entry.first));
    // Once the list is final: a problem with an errand's time is told at it.
    for (std::size_t k = 0; k < read.size(); ++k) origins_.field(m.errands[k].start, read[k].second);
  }
  if (auto route = node.optional("route")) {
    m.route_start = s.run.start_time;  // unless given: when each day begins
    if (auto start = route->optional("start")) {
      m.route_start = start->as_time_in_day();
      origins_.field(m.route_start, *start);
    }
    if (auto driver = route->optional("driver")) {
      m.route_driver = driver->as_choice<mission::RouteDriver>(
          {{"planner", mission::RouteDriver::kPlanner}, {"thesis", mission::RouteDriver::kThesis}});
    }
    const std::vector<StrictNode> steps = (*route)["steps"].items(1, 10'000);
    m.route.resize(steps.size());
    for (std::size_t i = 0; i < steps.size(); ++i) {
      mission::RouteStep& r = m.route[i];
      const StrictNode to = steps[i]["to"];
      r.place = to.as_string();
      r.goal = place(to, s);
      r.trigger = steps[i].get("trigger", std::string());
      if (steps[i].has("trigger")) origins_.field(r.trigger, steps[i]["trigger"]);
      steps[i].finish();
    }
    route->finish();
  }
  flag(node, "skip_idle", s.run.skip_idle);
  node.finish();
}

// {to: PLACE, at: [times]} or {to: PLACE or [PLACES], every_minutes: N, from: TIME, until: TIME}; a list of
// places is visited in turn. The period and its span are this notation's own: they only say which times.
void Reader::read_errand(const StrictNode& node, const Scenario& s,
                         std::vector<std::pair<mission::Errand, StrictNode>>& out) {
  const StrictNode to = node["to"];
  std::vector<StrictNode> places = to.is_sequence() ? to.items(1, 1000) : std::vector<StrictNode>{to};
  for (const StrictNode& p : places) place(p, s);    // each checked, also those no time reaches
  std::vector<std::pair<double, StrictNode>> times;  // each with where it is given
  const auto at = node.optional("at");
  const auto every = node.optional("every_minutes");
  if (at && every) node.fail("give either at or every_minutes, not both");
  if (at) {
    for (const StrictNode& time : at->items(1, kMaxErrandsPerDay))
      times.emplace_back(time.as_time_in_day(), time);
  } else if (every) {
    const double period = every->as_double(0.1, 1440.0) * 60.0;
    const StrictNode first = node["from"];
    const double from = first.as_time_in_day();
    const double until = node["until"].as_time_of_day();
    if (!(from < until)) node.fail("the errands must end after they start (from < until)");
    for (double t = from; t < until - 1e-9 && times.size() <= kMaxErrandsPerDay; t += period)
      times.emplace_back(t, first);
  } else {
    node.fail("missing required key 'at' (or 'every_minutes' with 'from' and 'until')");
  }
  for (std::size_t i = 0; i < times.size(); ++i) {
    const StrictNode& p = places[i % places.size()];
    out.emplace_back(mission::Errand{p.as_string(), place(p, s), times[i].first}, times[i].second);
  }
  node.finish();
}

void Reader::read_pictures(const StrictNode& node, PictureConfig& c) {
  origins_.section(c, node);
  if (auto vmaps = node.optional("vmaps"))
    c.vmaps_end_of_day = vmaps->as_choice<bool>({{"end_of_day", true}, {"none", false}});
  if (auto hours = node.optional("hours")) {
    const std::vector<StrictNode> items = hours->items(1, kHoursPerDay);
    c.hours.resize(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) whole(items[i], c.hours[i]);
  }
  number(node, "pixels_per_metre", c.pixels_per_metre);
  if (auto view = node.optional("view")) {
    c.view.emplace((*view)["min"].as_vec2(), (*view)["max"].as_vec2());
    origins_.field(*c.view, *view);
    view->finish();
  }
  flag(node, "learning_curve", c.learning_curve);
  if (auto video = node.optional("time_lapse")) {
    whole((*video)["day"], c.time_lapse_day);  // required
    number(*video, "every", c.time_lapse_period);
    number(*video, "fps", c.time_lapse_fps);
    video->finish();
  }
  node.finish();
}

void Reader::read_outputs(const StrictNode& node, OutputConfig& c) {
  origins_.section(c, node);
  flag(node, "trajectory", c.trajectory);
  node.finish();
}

void Reader::read_planner(const StrictNode& node, planning::PlannerConfig& c) {
  origins_.section(c, node);
  number(node, "resolution", c.resolution);
  number(node, "inflation_margin", c.inflation_margin);
  number(node, "v_weight", c.v_weight);
  number(node, "forbid_above", c.forbid_above);
  number(node, "bump_radius", c.bump_radius);
  flag(node, "spread_learned", c.spread_learned);
  flag(node, "reuse_plan", c.reuse_plan);
  node.finish();
}

void Reader::read_follower(const StrictNode& node, planning::FollowerConfig& c) {
  origins_.section(c, node);
  number(node, "lookahead", c.lookahead);
  number(node, "max_speed", c.max_speed);
  degrees(node, "max_turn_rate_deg", c.max_turn_rate);
  number(node, "goal_tolerance", c.goal_tolerance);
  degrees(node, "rotate_in_place_deg", c.rotate_in_place);
  node.finish();
}

void Reader::read_learning(const StrictNode& node, conditioning::LearningConfig& c) {
  origins_.section(c, node);
  if (auto model = node.optional("model")) {
    const std::string name = model->as_string();
    const std::optional<conditioning::ModelKind> kind = conditioning::parse_model_name(name);
    if (!kind) {
      std::string names;
      for (conditioning::ModelKind k : conditioning::kAllModelKinds)
        names += (names.empty() ? "" : ", ") + std::string(conditioning::model_name(k));
      model->fail("unknown model '" + name + "' (expected one of " + names + ")");
    }
    c.model = *kind;
  }
  if (auto pass = node.optional("pass")) {
    c.pass = pass->as_choice<conditioning::PassTiming>(
        {{"enter", conditioning::PassTiming::kEnter}, {"leave", conditioning::PassTiming::kLeave}});
  }
  if (auto rw = node.optional("rescorla_wagner")) {
    number(*rw, "refractory_s", c.refractory_s);
    rw->finish();
  }
  if (auto k = node.optional("rw_compound")) {
    number(*k, "alpha_place", c.compound.alpha_place);
    number(*k, "alpha_hour", c.compound.alpha_hour);
    number(*k, "alpha_weekday_hour", c.compound.alpha_weekday_hour);
    number(*k, "beta_absent", c.compound.beta_absent);
    number(*k, "forget_below", c.compound.forget_below);
    k->finish();
  }
  if (auto ph = node.optional("pearce_hall")) {
    number(*ph, "salience", c.pearce_hall.salience);
    number(*ph, "gamma", c.pearce_hall.gamma);
    number(*ph, "initial_alpha", c.pearce_hall.initial_alpha);
    ph->finish();
  }
  if (auto decay = node.optional("decay")) {
    if (auto shape = decay->optional("shape")) {
      c.decay.shape =
          shape->as_choice<conditioning::DecayShape>({{"exponential", conditioning::DecayShape::kExponential},
                                                      {"linear", conditioning::DecayShape::kLinear}});
    }
    number(*decay, "time_s", c.decay.time_s);
    decay->finish();
  }
  if (auto f = node.optional("frequency")) {
    number(*f, "prior_events", c.frequency.prior_events);
    number(*f, "prior_passes", c.frequency.prior_passes);
    f->finish();
  }
  if (auto fremen = node.optional("fremen")) {
    whole(*fremen, "order", c.fremen.order);
    number(*fremen, "week_s", c.fremen.week_s);
    fremen->finish();
  }
  if (auto explore = node.optional("explore")) {
    number(*explore, "after_s", c.explore.after_s);
    number(*explore, "scale", c.explore.scale);
    explore->finish();
  }
  node.finish();
}

void Reader::read_conditioning(const StrictNode& node, mission::RunConfig& run, bool model_named) {
  conditioning::ConditioningConfig& c = run.conditioning;
  origins_.section(c, node);
  // The old switch: enabled: false is learning.model: none.
  if (auto enabled = node.optional("enabled")) {
    const bool on = enabled->as_bool();
    if (model_named && on != run.learns()) {
      enabled->fail(std::string("says ") + (on ? "true" : "false") + " but learning.model is " +
                    std::string(conditioning::model_name(run.learning.model)) +
                    ": conditioning.enabled: false is the old name of learning.model: none; keep one");
    }
    if (!on) run.learning.model = conditioning::ModelKind::kNone;
  }
  number(node, "alpha", c.alpha);
  number(node, "lambda_present", c.lambda_present);
  number(node, "lambda_absent", c.lambda_absent);
  if (auto beta = node.optional("beta")) read_per_event(*beta, c.beta, false);
  if (auto angle = node.optional("angle_deg")) read_per_event(*angle, c.angle, true);
  number(node, "event_distance", c.event_distance);
  number(node, "erase_below", c.erase_below);
  whole(node, "max_entries_per_type", c.max_entries_per_type);
  if (auto keying = node.optional("keying")) {
    c.keying = keying->as_choice<conditioning::LayerKeying>(
        {{"hour_of_day", conditioning::LayerKeying::kHourOfDay},
         {"weekday_hour", conditioning::LayerKeying::kWeekdayHour}});
  }
  if (auto pose = node.optional("event_pose")) {
    c.event_pose = pose->as_choice<conditioning::EventPose>(
        {{"tick", conditioning::EventPose::kTick}, {"sensed", conditioning::EventPose::kSensed}});
  }
}

void Reader::read_per_event(const StrictNode& node, std::array<double, conditioning::kEventTypeCount>& values,
                            bool in_degrees) {
  if (!node.is_map()) node.fail("must map event names (hit_left, hit_front, ...) to numbers");
  for (const auto& item : node.node()) {
    const std::string name = item.first.Scalar();
    const std::optional<EventType> type = conditioning::parse_event_name(name);
    if (!type) {
      node.fail_key(name,
                    "unknown event (known: hit_left, hit_front, hit_right, approach, approached, danger)");
    }
    if (in_degrees) {
      degrees(node, name, values[index_of(*type)]);
    } else {
      number(node, name, values[index_of(*type)]);
    }
  }
}

// The grid is worked out here from the world's bounds, so its size and cell are checked before it is built.
conditioning::Grid Reader::read_grid(const StrictNode& node, const Scenario& s) const {
  const double cell = node.get_positive("cell_size", 0.4, 100.0);
  const auto origin = node.optional("origin");
  const auto size = node.optional("size");
  const std::optional<conditioning::Grid> fallback = default_grid(s, cell);
  // Told at the cell size, which is what makes the cells too many.
  const auto too_large = [&] {
    (node.has("cell_size") ? node["cell_size"] : node).fail(too_large_for(cell));
  };
  if (!fallback && !origin) too_large();
  const Eigen::Vector2d o =
      origin ? origin->as_vec2(-sim::kMaxCoordinate, sim::kMaxCoordinate) : fallback->origin();
  std::int64_t cols = fallback ? fallback->cols() : 0;
  std::int64_t rows = fallback ? fallback->rows() : 0;
  if (size) {
    const std::vector<StrictNode> v = size->items(2, 2);
    cols = v[0].as_int(1, kMaxGridCellsPerSide);
    rows = v[1].as_int(1, kMaxGridCellsPerSide);
  } else if (origin) {
    // Cover the world from the given origin.
    const Eigen::AlignedBox2d bounds = world_bounds(s);
    // As doubles first: an origin far away must not overflow the integer cast.
    const double fx = std::ceil((bounds.max().x() - o.x()) / cell);
    const double fy = std::ceil((bounds.max().y() - o.y()) / cell);
    if (!(fx >= 1.0 && fy >= 1.0)) node.fail("the grid's origin lies beyond the world: give its size too");
    if (!(fx <= kMaxGridCellsPerSide && fy <= kMaxGridCellsPerSide)) too_large();
    cols = static_cast<std::int64_t>(fx);
    rows = static_cast<std::int64_t>(fy);
  }
  node.finish();
  return conditioning::Grid(o, cell, static_cast<std::int32_t>(cols), static_cast<std::int32_t>(rows));
}

}  // namespace groundhog::scenario::detail
