#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include <Eigen/Geometry>

#include <groundhog/core/input_error.h>
#include <groundhog/io/atomic_file.h>
#include <groundhog/io/map_server.h>
#include <groundhog/io/strict_yaml.h>
#include <groundhog/io/text_format.h>
#include <groundhog/io/trajectory_file.h>
#include <groundhog/scenario/scenario.h>

namespace groundhog::scenario {
namespace {

using conditioning::EventType;
using io::StrictNode;

// Limits that keep a typo from asking for absurd work; each is far beyond any real scenario.
constexpr std::int64_t kMaxDays = 100'000;
constexpr std::int64_t kMaxRays = 1'000;
constexpr std::int64_t kMaxGridCellsPerSide = 1'000'000;
// [s] Below this the clock, start + steps * time_step, would stop advancing, and a day take 10^8 steps.
constexpr double kMinTimeStep = 1e-4;
// [m] Box2D's linear slop: it welds polygon corners closer than this.
constexpr double kMinCornerDistance = 0.005;
// The planner's dense grid costs about 20 bytes a cell: 10^8 cells is 2 GB, a 1 km x 1 km world at 0.1 m.
constexpr double kMaxPlanningCells = 1e8;

class Reader {
 public:
  explicit Reader(std::filesystem::path file) : file_(std::move(file)), folder_(file_.parent_path()) {}

  Scenario read(const StrictNode& root) {
    Scenario s;
    s.file = file_;
    s.name = root.get("name", file_.stem().string());
    if (s.name.empty()) root["name"].fail("must not be empty");
    if (auto run = root.optional("run")) s.run = read_run(*run);
    if (auto seed = root.optional("seed"))
      s.run.seed = static_cast<std::uint64_t>(seed->as_int(0, INT64_MAX));
    if (auto world = root.optional("world")) s.sim.world = read_world(*world);
    s.sim.robot = read_robot(root["robot"]);
    if (auto sensors = root.optional("sensors")) read_sensors(*sensors, s.sim.robot);
    if (auto interpreter = root.optional("interpreter")) s.sim.interpreter = read_interpreter(*interpreter);
    if (auto reflexes = root.optional("reflexes")) s.sim.reflexes = read_reflexes(*reflexes);
    if (auto step = root.optional("time_step")) s.sim.time_step = step->as_double(kMinTimeStep, 0.1);
    if (auto places = root.optional("places")) s.places = read_places(*places);
    s.missions.dock = s.sim.robot.start;
    if (auto missions = root.optional("missions")) read_missions(*missions, s);
    if (auto planner = root.optional("planner")) s.planner = read_planner(*planner);
    if (auto follower = root.optional("follower")) s.follower = read_follower(*follower, s.sim.robot.drive);
    if (auto pictures = root.optional("pictures")) s.pictures = read_pictures(*pictures, s.run.days);
    const std::optional<StrictNode> conditioning = root.optional("conditioning");
    if (conditioning) read_conditioning(*conditioning, s);
    s.grid = conditioning && conditioning->has("grid") ? read_grid((*conditioning)["grid"], s)
                                                       : default_grid(s, s.conditioning.event_distance);
    if (conditioning) conditioning->finish();
    root.finish();
    check_planning_size(s, root);
    return s;
  }

 private:
  // The file a node names, relative to the scenario's folder; the tree is given the absolute path, so that
  // the resolved scenario written beside a run's outputs reads the same files from there.
  std::filesystem::path resolve(const StrictNode& node) const {
    const std::filesystem::path path = node.as_string();
    const std::filesystem::path resolved = path.is_absolute() ? path : folder_ / path;
    if (!std::filesystem::exists(resolved)) {
      node.fail("file not found: " + path.string() +
                (path.is_absolute() ? "" : " (relative to the scenario's folder)"));
    }
    if (!std::filesystem::is_regular_file(resolved)) node.fail("not a regular file: " + path.string());
    YAML::Node in_tree = node.node();  // a handle into the tree: assigning writes through it
    in_tree = std::filesystem::absolute(resolved).lexically_normal().string();
    return resolved;
  }

  RunConfig read_run(const StrictNode& node) {
    RunConfig run;
    if (auto start = node.optional("start")) {
      if (auto day = start->optional("weekday")) run.start_weekday = read_weekday(*day);
      if (auto day = start->optional("day")) run.first_day = day->as_int(1, kMaxDays) - 1;
      if (auto time = start->optional("time")) {
        run.start_time = time->as_time_of_day();
        if (run.start_time >= kSecondsPerDay) time->fail("must be before 24:00");
      }
      start->finish();
    }
    if (auto days = node.optional("days")) run.days = static_cast<int>(days->as_int(1, kMaxDays));
    node.finish();
    return run;
  }

  static Weekday read_weekday(const StrictNode& node) {
    const std::optional<Weekday> day = parse_weekday(node.as_string());
    if (!day)
      node.fail("must be a weekday Mon..Fri (the robot does not work weekends), not '" + node.as_string() +
                "'");
    return *day;
  }

  // [x, y] or [x, y, heading_deg]
  static Pose2 read_pose(const StrictNode& node) {
    if (!node.is_sequence() || node.node().size() < 2 || node.node().size() > 3) {
      node.fail("must be a pose [x, y] or [x, y, heading_deg]");
    }
    const std::vector<StrictNode> v = node.items();
    const double heading = v.size() == 3 ? deg_to_rad(v[2].as_double(-360.0, 360.0)) : 0.0;
    return Pose2(coordinate(v[0]), coordinate(v[1]), wrap_angle(heading));
  }

  static std::vector<Eigen::Vector2d> read_points(const StrictNode& node, std::size_t min, std::size_t max) {
    std::vector<Eigen::Vector2d> points;
    for (const StrictNode& item : node.items(min, max)) points.push_back(point(item));
    return points;
  }

  // A position in the world, within the range where Box2D keeps its precision.
  static double coordinate(const StrictNode& node) {
    return node.as_double(-sim::kMaxCoordinate, sim::kMaxCoordinate);
  }
  static Eigen::Vector2d point(const StrictNode& node) {
    return node.as_vec2(-sim::kMaxCoordinate, sim::kMaxCoordinate);
  }

  static double polygon_area(const std::vector<Eigen::Vector2d>& p) {
    double twice = 0.0;
    for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
      twice += p[j].x() * p[i].y() - p[i].x() * p[j].y();
    return 0.5 * twice;
  }

  static sim::CalendarWindow read_window(const StrictNode& node) {
    sim::CalendarWindow window;
    if (auto days = node.optional("days")) {
      window.weekdays.fill(false);
      for (const StrictNode& day : days->items(1, kWeekdayCount))
        window.weekdays[static_cast<int>(read_weekday(day))] = true;
    }
    if (auto from = node.optional("from")) window.from = from->as_time_of_day();
    if (auto to = node.optional("to")) window.to = to->as_time_of_day();
    if (!(window.from < window.to)) node.fail("the window must end after it starts (from < to)");
    node.finish();
    return window;
  }

  sim::WorldConfig read_world(const StrictNode& node) {
    sim::WorldConfig world;
    if (auto map = node.optional("map")) {
      world.map = std::make_shared<const OccupancyGrid>(io::load_map_server(resolve(*map)));
      const Eigen::Vector2d lo = world.map->origin();
      const Eigen::Vector2d hi = lo + world.map->size();
      if (!(lo.cwiseAbs().maxCoeff() <= sim::kMaxCoordinate &&
            hi.cwiseAbs().maxCoeff() <= sim::kMaxCoordinate))
        map->fail("the map reaches beyond " + io::format_number(sim::kMaxCoordinate) +
                  " m of the world's origin (its origin and size)");
    }
    if (auto walls = node.optional("walls")) {
      for (const StrictNode& wall : walls->items()) {
        const std::vector<Eigen::Vector2d> ends = read_points(wall, 2, 2);
        if ((ends[0] - ends[1]).norm() < 1e-6) wall.fail("a wall's two ends must differ");
        world.walls.push_back({ends[0], ends[1]});
      }
    }
    if (auto obstacles = node.optional("obstacles")) {
      for (const StrictNode& obstacle : obstacles->items()) world.obstacles.push_back(read_convex(obstacle));
    }
    if (auto boxes = node.optional("boxes")) {
      for (const StrictNode& box : boxes->items()) world.boxes.push_back(read_box(box));
    }
    if (auto hazards = node.optional("hazards")) {
      for (const StrictNode& hazard : hazards->items()) {
        sim::HazardConfig h;
        h.name = hazard.get("name", std::string("hazard"));
        h.polygon = read_points(hazard["polygon"], 3, 1000);
        if (std::abs(polygon_area(h.polygon)) < 1e-9) hazard["polygon"].fail("the polygon has no area");
        hazard.finish();
        world.hazards.push_back(std::move(h));
      }
    }
    if (auto crowds = node.optional("crowds")) {
      for (const StrictNode& crowd : crowds->items()) world.crowd_flows.push_back(read_flow(crowd));
    }
    if (auto replays = node.optional("replays")) {
      for (const StrictNode& replay : replays->items()) world.crowd_replays.push_back(read_replay(replay));
    }
    node.finish();
    return world;
  }

  static sim::ConvexObstacle read_convex(const StrictNode& node) {
    std::vector<Eigen::Vector2d> v = read_points(node, 3, 8);
    const double area = polygon_area(v);
    if (area < 0.0) std::reverse(v.begin(), v.end());
    if (std::abs(area) < 1e-6) node.fail("the polygon has no area");
    for (std::size_t i = 0; i < v.size(); ++i) {
      // Box2D welds corners closer than its linear slop, and a polygon left with fewer is no polygon.
      if ((v[(i + 1) % v.size()] - v[i]).norm() < kMinCornerDistance)
        node.fail("the polygon's corners must be at least 5 mm apart");
      const Eigen::Vector2d e1 = v[(i + 1) % v.size()] - v[i];
      const Eigen::Vector2d e2 = v[(i + 2) % v.size()] - v[(i + 1) % v.size()];
      if (e1.x() * e2.y() - e1.y() * e2.x() <= 1e-9)
        node.fail("the polygon must be convex, with no three points in a line");
    }
    return {v};
  }

  static sim::BoxConfig read_box(const StrictNode& node) {
    sim::BoxConfig box;
    box.name = node.get("name", std::string("box"));
    if (auto size = node.optional("size")) {
      box.size = size->as_vec2();
      if (!(box.size.x() > 0.0 && box.size.y() > 0.0)) size->fail("both sides must be > 0");
      if (!(box.size.maxCoeff() <= sim::kMaxCoordinate))
        size->fail("a side longer than " + io::format_number(sim::kMaxCoordinate) + " m leaves the world");
    }
    const auto pose = node.optional("pose");
    const auto placements = node.optional("placements");
    if (pose && placements) node.fail("give either pose or placements, not both");
    if (pose) box.placements.push_back(read_pose(*pose));
    if (placements) {
      // An empty item (~) is a turn when the box is away.
      for (const StrictNode& p : placements->items(1, 10'000)) {
        box.placements.push_back(p.node().IsNull() ? std::nullopt : std::optional<Pose2>(read_pose(p)));
      }
    }
    if (box.placements.empty()) node.fail("missing required key 'pose' (or 'placements')");
    for (const auto& placement : box.placements) {
      if (placement &&
          !((placement->p_W.cwiseAbs().array() + 0.5 * box.size.norm()) <= sim::kMaxCoordinate).all())
        (pose ? *pose : *placements)
            .fail("the box reaches beyond " + io::format_number(sim::kMaxCoordinate) +
                  " m of the world's origin");
    }
    if (auto window = node.optional("window")) box.window = read_window(*window);
    box.advance_on = node.get("advance_on", std::string());
    if (!box.advance_on.empty() && box.advance_on != "back_at_start") {
      node["advance_on"].fail("unknown trigger '" + box.advance_on + "' (known: back_at_start)");
    }
    node.finish();
    return box;
  }

  static sim::CrowdFlowConfig read_flow(const StrictNode& node) {
    sim::CrowdFlowConfig flow;
    flow.route = read_points(node["route"], 2, 1000);
    double length = 0.0;
    for (std::size_t i = 1; i < flow.route.size(); ++i) length += (flow.route[i] - flow.route[i - 1]).norm();
    if (length < 1e-6) node["route"].fail("the route has no length");
    if (auto window = node.optional("window")) flow.window = read_window(*window);
    if (auto per_minute = node.optional("per_minute")) {
      const double window_minutes = (flow.window.to - flow.window.from) / 60.0;
      const double most = std::floor(sim::kMaxArrivalsPerWindow / window_minutes);
      flow.spawn_rate = per_minute->as_double(0.0, most, true) / 60.0;
    }
    if (auto speed = node.optional("speed"))
      flow.speed_mean = speed->as_double(sim::kMinWalkingSpeed, 10.0, true);
    flow.speed_spread = node.get_in("speed_sd", flow.speed_spread, 0.0, 10.0);
    // Speeds are drawn within two standard deviations of the mean.
    if (flow.speed_mean + 2.0 * flow.speed_spread > sim::kMaxPersonSpeed)
      node.fail("speed + 2 speed_sd must not exceed " + io::format_number(sim::kMaxPersonSpeed) + " m/s");
    flow.lateral_spread = node.get_in("lateral_spread", flow.lateral_spread, 0.0, 100.0);
    flow.radius = node.get_in("radius", flow.radius, 0.05, 2.0);
    node.get("name", std::string());
    node.finish();
    if (const std::string problem = sim::find_problem(flow); !problem.empty()) node.fail(problem);
    return flow;
  }

  sim::CrowdReplayConfig read_replay(const StrictNode& node) {
    sim::CrowdReplayConfig replay;
    io::TrajectoryTiming timing;
    if (auto step = node.optional("frame_step"))
      timing.frame_step = static_cast<int>(step->as_int(1, 1'000'000));
    timing.frame_period = node.get_in("frame_period", timing.frame_period, 1e-3, 3600.0);
    replay.tracks = io::load_trajectories(resolve(node["file"]), timing);
    if (auto offset = node.optional("offset")) replay.offset = point(*offset);
    replay.rotation = deg_to_rad(node.get_in("rotation_deg", 0.0, -360.0, 360.0));
    replay.scale = node.get_positive("scale", 1.0, 1000.0);
    if (auto window = node.optional("window")) replay.window = read_window(*window);
    if (auto region = node.optional("region")) {
      replay.region_min = point((*region)["min"]);
      replay.region_max = point((*region)["max"]);
      if (!(replay.region_min.array() < replay.region_max.array()).all())
        region->fail("min must be below max");
      region->finish();
    }
    replay.radius = node.get_in("radius", replay.radius, 0.05, 2.0);
    node.get("name", std::string());
    node.finish();
    if (const std::string problem = sim::find_problem(replay); !problem.empty()) node.fail(problem);
    // Rotation keeps distances: bound the farthest sample, scaled, plus the offset.
    double farthest = 0.0;
    for (const sim::PedestrianTrack& track : replay.tracks) {
      for (const Eigen::Vector2d& p : track.p) farthest = std::max(farthest, p.norm());
    }
    const double reach = replay.scale * farthest + replay.offset.norm();
    if (!(reach <= sim::kMaxCoordinate)) {
      node.fail("the replayed tracks reach " + io::format_number(std::ceil(reach)) +
                " m from the world's origin, beyond " + io::format_number(sim::kMaxCoordinate) +
                " m: check scale and offset");
    }
    return replay;
  }

  static sim::RobotConfig read_robot(const StrictNode& node) {
    sim::RobotConfig robot;
    robot.start = read_pose(node["start"]);
    robot.radius = node.get_in("radius", robot.radius, 0.05, 2.0);
    robot.mass = node.get_in("mass", robot.mass, 0.1, 1000.0);
    sim::DriveLimits& d = robot.drive;
    d.max_speed = node.get_in("max_speed", d.max_speed, 0.01, 10.0);
    d.max_turn_rate = deg_to_rad(node.get_in("max_turn_rate_deg", rad_to_deg(d.max_turn_rate), 1.0, 3600.0));
    d.max_accel = node.get_positive("max_accel", d.max_accel, 100.0);
    d.max_turn_accel =
        deg_to_rad(node.get_positive("max_turn_accel_deg", rad_to_deg(d.max_turn_accel), 36000.0));
    d.wheel_separation = node.get_in("wheel_separation", d.wheel_separation, 0.01, 2.0 * robot.radius);
    if (auto bumpers = node.optional("bumpers")) {
      sim::BumperConfig& b = robot.bumpers;
      b.front_half_width =
          deg_to_rad(bumpers->get_in("front_half_width_deg", rad_to_deg(b.front_half_width), 1.0, 89.0));
      b.side_limit = deg_to_rad(bumpers->get_in("side_limit_deg", rad_to_deg(b.side_limit), 1.0, 180.0));
      if (b.side_limit <= b.front_half_width)
        bumpers->fail("side_limit_deg must exceed front_half_width_deg");
      bumpers->finish();
    }
    if (auto noise = node.optional("odometry_noise")) {
      robot.odometry.translation = noise->get_in("translation", 0.0, 0.0, 1.0);
      robot.odometry.rotation = noise->get_in("rotation", 0.0, 0.0, 1.0);
      noise->finish();
    }
    node.finish();
    return robot;
  }

  static void read_sensors(const StrictNode& node, sim::RobotConfig& robot) {
    if (auto depth = node.optional("depth")) {
      sim::DepthConfig& d = robot.depth;
      d.field_of_view = deg_to_rad(depth->get_in("fov_deg", rad_to_deg(d.field_of_view), 1.0, 360.0));
      if (auto rays = depth->optional("rays")) d.rays = static_cast<int>(rays->as_int(1, kMaxRays));
      d.min_range = depth->get_in("min_range", d.min_range, 0.0, 100.0);
      d.max_range = depth->get_in("max_range", d.max_range, 0.01, 100.0);
      if (d.min_range >= d.max_range) depth->fail("min_range must be below max_range");
      d.rate = depth->get_in("rate", d.rate, 0.01, 1000.0);
      if (auto mount = depth->optional("mount")) d.mount = mount->as_vec2(-1.0, 1.0);
      depth->finish();
    }
    node.finish();
  }

  static sim::InterpreterConfig read_interpreter(const StrictNode& node) {
    sim::InterpreterConfig c;
    c.approach_events = node.get("approach_events", c.approach_events);
    c.approached_events = node.get("approached_events", c.approached_events);
    if (auto scans = node.optional("consecutive_scans"))
      c.consecutive_scans = static_cast<int>(scans->as_int(1, 100));
    c.approach_distance = node.get_positive("approach_distance", c.approach_distance, 100.0);
    c.approach_min_speed = node.get_in("approach_min_speed", c.approach_min_speed, 0.0, 10.0);
    c.approach_tolerance = node.get_in("approach_tolerance", c.approach_tolerance, 0.0, 10.0);
    c.approached_distance = node.get_positive("approached_distance", c.approached_distance, 100.0);
    c.approached_margin = node.get_positive("approached_margin", c.approached_margin, 100.0);
    c.rearm_time = node.get_in("rearm_time", c.rearm_time, 0.0, 3600.0);
    c.max_turn_rate =
        deg_to_rad(node.get_positive("max_turn_rate_deg", rad_to_deg(c.max_turn_rate), 36000.0));
    c.max_jump = node.get_positive("max_jump", c.max_jump, 100.0);
    c.ahead_half_angle =
        deg_to_rad(node.get_in("ahead_half_angle_deg", rad_to_deg(c.ahead_half_angle), 0.0, 180.0));
    node.finish();
    return c;
  }

  static sim::ReflexConfig read_reflexes(const StrictNode& node) {
    sim::ReflexConfig c;
    c.back_off_distance = node.get_in("back_off_distance", c.back_off_distance, 0.0, 5.0);
    c.danger_back_off_distance =
        node.get_in("danger_back_off_distance", c.danger_back_off_distance, 0.0, 5.0);
    c.back_off_speed = node.get_positive("back_off_speed", c.back_off_speed, 10.0);
    c.turn_angle = deg_to_rad(node.get_in("turn_angle_deg", rad_to_deg(c.turn_angle), 0.0, 180.0));
    c.turn_rate = deg_to_rad(node.get_positive("turn_rate_deg", rad_to_deg(c.turn_rate), 3600.0));
    c.slow_distance = node.get_in("slow_distance", c.slow_distance, 0.0, 100.0);
    c.stop_distance = node.get_in("stop_distance", c.stop_distance, 0.0, 100.0);
    if (c.stop_distance >= c.slow_distance && c.slow_distance > 0.0)
      node.fail("stop_distance must be below slow_distance");
    c.creep_speed = node.get_in("creep_speed", c.creep_speed, 0.0, 10.0);
    c.timeout = node.get_positive("timeout", c.timeout, 86400.0);
    node.finish();
    return c;
  }

  static std::map<std::string, Pose2> read_places(const StrictNode& node) {
    std::map<std::string, Pose2> places;
    if (!node.is_map()) node.fail("must be a mapping of names to poses [x, y, heading_deg]");
    for (const auto& item : node.node()) {
      const std::string name = item.first.Scalar();
      places[name] = read_pose(node[name]);
    }
    return places;
  }

  static const Pose2& place(const StrictNode& node, const Scenario& s) {
    const std::string name = node.as_string();
    const auto it = s.places.find(name);
    if (it == s.places.end()) {
      std::string known;
      for (const auto& [n, pose] : s.places) known += (known.empty() ? "" : ", ") + n;
      node.fail("unknown place '" + name + "' (places: " + (known.empty() ? "none" : known) + ")");
    }
    return it->second;
  }

  static void read_missions(const StrictNode& node, Scenario& s) {
    mission::MissionConfig& m = s.missions;
    if (auto dock = node.optional("dock")) {
      m.dock_place = dock->as_string();
      m.dock = place(*dock, s);
    } else if (const auto it = s.places.find("dock"); it != s.places.end()) {
      m.dock = it->second;
    }
    m.errand_timeout = node.get_in("timeout", m.errand_timeout, 1.0, 86400.0);
    if (auto errands = node.optional("errands")) {
      for (const StrictNode& errand : errands->items()) read_errand(errand, s);
      std::stable_sort(m.errands.begin(), m.errands.end(),
                       [](const mission::Errand& a, const mission::Errand& b) { return a.start < b.start; });
    }
    if (auto route = node.optional("route")) {
      if (auto start = route->optional("start")) m.route_start = start->as_time_of_day();
      if (auto driver = route->optional("driver")) {
        m.route_driver = driver->as_choice<mission::RouteDriver>(
            {{"planner", mission::RouteDriver::kPlanner}, {"thesis", mission::RouteDriver::kThesis}});
      }
      for (const StrictNode& step : (*route)["steps"].items(1, 10'000)) {
        mission::RouteStep r;
        const StrictNode to = step["to"];
        r.place = to.as_string();
        r.goal = place(to, s);
        r.trigger = step.get("trigger", std::string());
        if (!r.trigger.empty() && r.trigger != "back_at_start") {
          step["trigger"].fail("unknown trigger '" + r.trigger + "' (known: back_at_start)");
        }
        step.finish();
        m.route.push_back(std::move(r));
      }
      route->finish();
    }
    s.skip_idle = node.get("skip_idle", true);
    node.finish();
  }

  // {to: PLACE, at: [times]} or {to: PLACE or [PLACES], every_minutes: N, from: TIME, until: TIME}; a list of
  // places is visited in turn.
  static void read_errand(const StrictNode& node, Scenario& s) {
    const StrictNode to = node["to"];
    std::vector<StrictNode> places = to.is_sequence() ? to.items(1, 1000) : std::vector<StrictNode>{to};
    std::vector<double> times;
    const auto at = node.optional("at");
    const auto every = node.optional("every_minutes");
    if (at && every) node.fail("give either at or every_minutes, not both");
    if (at) {
      for (const StrictNode& time : at->items(1, 10'000)) times.push_back(time.as_time_of_day());
    } else if (every) {
      const double period = every->as_double(0.1, 1440.0) * 60.0;
      const double from = node["from"].as_time_of_day();
      const double until = node["until"].as_time_of_day();
      if (!(from < until)) node.fail("the errands must end after they start (from < until)");
      for (double t = from; t < until - 1e-9; t += period) times.push_back(t);
    } else {
      node.fail("missing required key 'at' (or 'every_minutes' with 'from' and 'until')");
    }
    for (std::size_t i = 0; i < times.size(); ++i) {
      const StrictNode& p = places[i % places.size()];
      s.missions.errands.push_back({p.as_string(), place(p, s), times[i]});
    }
    node.finish();
  }

  static PictureConfig read_pictures(const StrictNode& node, int days) {
    PictureConfig c;
    if (auto vmaps = node.optional("vmaps"))
      c.vmaps_end_of_day = vmaps->as_choice<bool>({{"end_of_day", true}, {"none", false}});
    if (auto hours = node.optional("hours")) {
      for (const StrictNode& hour : hours->items(1, kHoursPerDay))
        c.hours.push_back(static_cast<int>(hour.as_int(0, 23)));
    }
    c.pixels_per_metre = node.get_in("pixels_per_metre", 0.0, 0.0, 1000.0);
    c.learning_curve = node.get("learning_curve", true);
    if (auto video = node.optional("time_lapse")) {
      c.time_lapse_day = static_cast<int>((*video)["day"].as_int(1, std::max(1, days)));
      c.time_lapse_period = video->get_in("every", c.time_lapse_period, 1.0, 86400.0);
      c.time_lapse_fps = video->get_in("fps", c.time_lapse_fps, 0.1, 120.0);
      video->finish();
    }
    node.finish();
    return c;
  }

  static planning::PlannerConfig read_planner(const StrictNode& node) {
    planning::PlannerConfig c;
    c.resolution = node.get_in("resolution", c.resolution, 0.01, 10.0);
    c.inflation_margin = node.get_in("inflation_margin", c.inflation_margin, 0.0, 10.0);
    c.v_weight = node.get_in("v_weight", c.v_weight, 0.0, 1000.0);
    c.forbid_above = node.get_in("forbid_above", c.forbid_above, 0.0, 1000.0);
    c.bump_radius = node.get_in("bump_radius", c.bump_radius, 0.0, 10.0);
    c.spread_learned = node.get("spread_learned", c.spread_learned);
    node.finish();
    return c;
  }

  static planning::FollowerConfig read_follower(const StrictNode& node, const sim::DriveLimits& drive) {
    planning::FollowerConfig c;
    c.lookahead = node.get_in("lookahead", c.lookahead, 0.05, 10.0);
    c.max_speed = node.get_in("max_speed", std::min(c.max_speed, drive.max_speed), 0.01, drive.max_speed);
    c.max_turn_rate = deg_to_rad(
        node.get_in("max_turn_rate_deg", rad_to_deg(c.max_turn_rate), 1.0, rad_to_deg(drive.max_turn_rate)));
    c.goal_tolerance = node.get_in("goal_tolerance", c.goal_tolerance, 0.01, 10.0);
    c.rotate_in_place =
        deg_to_rad(node.get_in("rotate_in_place_deg", rad_to_deg(c.rotate_in_place), 1.0, 180.0));
    node.finish();
    return c;
  }

  static void read_conditioning(const StrictNode& node, Scenario& s) {
    conditioning::ConditioningConfig& c = s.conditioning;
    s.conditioning_enabled = node.get("enabled", true);
    if (auto alpha = node.optional("alpha")) c.alpha = alpha->as_double(0.0, 1.0, true);
    c.lambda_present = node.get_in("lambda_present", c.lambda_present, 0.0, 100.0);
    c.lambda_absent = node.get_in("lambda_absent", c.lambda_absent, 0.0, 100.0);
    if (auto beta = node.optional("beta")) read_per_event(*beta, c.beta, 0.0, 1.0, true);
    if (auto angle = node.optional("angle_deg")) {
      std::array<double, conditioning::kEventTypeCount> degrees;
      for (EventType type : conditioning::kAllEventTypes)
        degrees[index_of(type)] = rad_to_deg(c.angle_of(type));
      read_per_event(*angle, degrees, -360.0, 360.0, false);
      for (EventType type : conditioning::kAllEventTypes)
        c.angle[index_of(type)] = deg_to_rad(degrees[index_of(type)]);
    }
    c.event_distance = node.get_in("event_distance", c.event_distance, 0.0, 10.0);
    c.erase_below = node.get_in("erase_below", c.erase_below, 0.0, 100.0);
    if (auto max = node.optional("max_entries_per_type"))
      c.max_entries_per_type = static_cast<int>(max->as_int(1, 2));
    if (auto keying = node.optional("keying")) {
      c.keying = keying->as_choice<conditioning::LayerKeying>(
          {{"hour_of_day", conditioning::LayerKeying::kHourOfDay},
           {"weekday_hour", conditioning::LayerKeying::kWeekdayHour}});
    }
    if (auto pose = node.optional("event_pose")) {
      c.event_pose = pose->as_choice<conditioning::EventPose>(
          {{"tick", conditioning::EventPose::kTick}, {"sensed", conditioning::EventPose::kSensed}});
    }
    const std::string problem = conditioning::find_problem(c);
    if (!problem.empty()) node.fail(problem);
  }

  static void read_per_event(const StrictNode& node,
                             std::array<double, conditioning::kEventTypeCount>& values, double lo, double hi,
                             bool lo_open) {
    if (!node.is_map()) node.fail("must map event names (hit_left, hit_front, ...) to numbers");
    for (const auto& item : node.node()) {
      const std::string name = item.first.Scalar();
      const std::optional<EventType> type = conditioning::parse_event_name(name);
      if (!type) {
        StrictNode(item.first, node.path() + "." + name, std::make_shared<const std::string>(node.source()))
            .fail("unknown event (known: hit_left, hit_front, hit_right, approach, approached, danger)");
      }
      values[index_of(*type)] = node[name].as_double(lo, hi, lo_open);
    }
  }

  static conditioning::Grid read_grid(const StrictNode& node, const Scenario& s) {
    const double cell = node.get_positive("cell_size", 0.4, 100.0);
    const auto origin = node.optional("origin");
    const auto size = node.optional("size");
    conditioning::Grid fallback = default_grid(s, s.conditioning.event_distance, cell);
    Eigen::Vector2d o = origin ? point(*origin) : fallback.origin();
    std::int64_t cols = fallback.cols();
    std::int64_t rows = fallback.rows();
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
      if (!(fx <= kMaxGridCellsPerSide && fy <= kMaxGridCellsPerSide)) node.fail("the grid is too large");
      cols = static_cast<std::int64_t>(fx);
      rows = static_cast<std::int64_t>(fy);
    }
    if (cols > kMaxGridCellsPerSide || rows > kMaxGridCellsPerSide) node.fail("the grid is too large");
    node.finish();
    return conditioning::Grid(o, cell, static_cast<std::int32_t>(cols), static_cast<std::int32_t>(rows));
  }

  // The path planner keeps a dense grid over the conditioning grid and the map: refuse one that would not
  // fit.
  static void check_planning_size(const Scenario& s, const StrictNode& root) {
    const Eigen::AlignedBox2d box = mission::planning_bounds(s.grid, s.sim.world);
    const Eigen::Vector2d cells = (box.sizes() / s.planner.resolution).array().ceil();
    const double count = cells.x() * cells.y();
    if (!(count <= kMaxPlanningCells)) {  // also when the count is not finite
      root.fail("the world is too large for the path planner: its grid would have " +
                io::format_number(count) + " cells of " + io::format_number(s.planner.resolution) +
                " m, at most " + std::to_string(static_cast<long long>(kMaxPlanningCells)) +
                " fit (give planner.resolution a coarser value, or conditioning.grid a smaller size)");
    }
  }

  // Everything the robot can reach or sense: the map, walls, obstacles, boxes, hazards, routes, places.
  static Eigen::AlignedBox2d world_bounds(const Scenario& s) {
    Eigen::AlignedBox2d box(s.sim.robot.start.p_W);
    const sim::WorldConfig& w = s.sim.world;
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
    return box;
  }

  // Cells of `cell` metres aligned on multiples of the cell size from the world frame's origin, covering the
  // world and an event's distance around it.
  static conditioning::Grid default_grid(const Scenario& s, double margin, double cell = 0.4) {
    const Eigen::AlignedBox2d bounds = world_bounds(s);
    const Eigen::Vector2d lo = bounds.min().array() - margin;
    const Eigen::Vector2d hi = bounds.max().array() + margin;
    const Eigen::Vector2d origin = (lo / cell).array().floor() * cell;
    const Eigen::Vector2d cells = ((hi - origin) / cell).array().ceil().max(1.0);
    if (cells.maxCoeff() > kMaxGridCellsPerSide) {
      throw InputError(s.file.string() + ": the world is too large for a conditioning grid of " +
                       io::format_number(cell) + " m cells");
    }
    return conditioning::Grid(origin, cell, static_cast<std::int32_t>(cells.x()),
                              static_cast<std::int32_t>(cells.y()));
  }

  std::filesystem::path file_;
  std::filesystem::path folder_;
};

YAML::Node apply_overrides(YAML::Node root, const std::vector<Override>& overrides,
                           const std::string& source) {
  for (const Override& o : overrides) {
    YAML::Node value;
    try {
      value = YAML::Load(o.value);
    } catch (const YAML::ParserException& e) {
      throw InputError("--set " + o.path + "=" + o.value + ": YAML syntax error: " + e.msg);
    }
    std::vector<std::string> keys;
    std::size_t start = 0;
    while (true) {
      const std::size_t dot = o.path.find('.', start);
      keys.push_back(o.path.substr(start, dot - start));
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    // Walk down with copies of the handles: assigning through operator[] would rebind, not descend. A
    // section the file leaves out is made, so that --set conditioning.beta.danger=0.5 works without one.
    std::vector<YAML::Node> chain = {root};
    for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
      if (keys[i].empty()) throw InputError("--set " + o.path + ": empty key in the path");
      YAML::Node parent = chain.back();
      const YAML::Node existing = parent[keys[i]];
      if (!existing.IsDefined() || existing.IsNull()) {
        parent[keys[i]] = YAML::Node(YAML::NodeType::Map);
      } else if (!existing.IsMap()) {
        throw InputError("--set " + o.path + ": '" + keys[i] + "' is not a mapping in " + source);
      }
      chain.push_back(parent[keys[i]]);
    }
    if (keys.back().empty()) throw InputError("--set " + o.path + ": empty key in the path");
    YAML::Node parent = chain.back();
    parent[keys.back()] = value;
  }
  return root;
}

// The tree as read, after the overrides and with absolute file paths, as YAML that this reader takes back.
std::string resolved_text(const YAML::Node& root, const std::filesystem::path& file,
                          const std::vector<Override>& overrides) {
  YAML::Emitter out;
  out.SetSeqFormat(YAML::Flow);  // points and poses on one line; lists of mappings stay valid YAML
  out << root;
  std::string header = "# " + file.filename().string() + " as this run read it";
  for (const Override& o : overrides)
    header += (&o == &overrides.front() ? ", with --set " : " --set ") + o.path + "=" + o.value;
  std::replace(header.begin(), header.end(), '\n', ' ');  // one comment line, whatever a value holds
  return header + "\n" + out.c_str() + "\n";
}

}  // namespace

Override parse_override(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set " + text +
                     ": expected KEY=VALUE, with KEY a dotted path such as conditioning.enabled");
  }
  return {text.substr(0, eq), text.substr(eq + 1)};
}

Scenario parse_scenario(const std::string& text, const std::filesystem::path& file,
                        const std::vector<Override>& overrides) {
  StrictNode root = StrictNode::parse(text, file.string());
  if (!overrides.empty()) {
    root = StrictNode(apply_overrides(root.node(), overrides, file.string()), "",
                      std::make_shared<const std::string>(file.string()));
  }
  if (!root.is_map()) root.fail("a scenario must be a mapping of keys (world, robot, run, ...)");
  Scenario s = Reader(file).read(root);
  s.resolved = resolved_text(root.node(), file, overrides);
  return s;
}

mission::RunConfig run_config(const Scenario& s) {
  mission::RunConfig c;
  c.sim = s.sim;
  c.missions = s.missions;
  c.planner = s.planner;
  c.follower = s.follower;
  c.conditioning_enabled = s.conditioning_enabled;
  c.conditioning = s.conditioning;
  c.grid = s.grid;
  c.seed = s.run.seed;
  c.calendar = s.run.calendar();
  c.start_time = s.run.start();
  c.days = s.run.days;
  c.skip_idle = s.skip_idle;
  return c;
}

Scenario load_scenario(const std::filesystem::path& file, const std::vector<Override>& overrides) {
  return parse_scenario(io::read_file(file), file, overrides);
}

}  // namespace groundhog::scenario
