#include <algorithm>
#include <cassert>
#include <cmath>
#include <span>

#include <groundhog/conditioning/models.h>
#include <groundhog/conditioning/rescorla_wagner.h>
#include <groundhog/mission/calendar_truth.h>
#include <groundhog/mission/navigator.h>
#include <groundhog/planning/taut_path.h>

namespace groundhog::mission {
namespace {

using conditioning::EventType;

// The planner of the thesis's route driver: every remembered cell is avoided while a way round exists; where
// none does, a cell's V weighs so much that the way goes through the smallest V (a cell of V = 10 costs as
// much as 100 of its length of free floor).
planning::PlannerConfig thesis_driver_config(const RunConfig& c) {
  planning::PlannerConfig driver = c.planner;
  driver.forbid_above = c.conditioning.erase_below;  // every remembered cell holds at least this
  driver.v_weight = 1000.0;
  return driver;
}

}  // namespace

std::unique_ptr<conditioning::LearningModel> make_run_model(const RunConfig& config) {
  return conditioning::make_model(config.learning, config.conditioning, config.grid, model_truth(config));
}

Navigator::Navigator(const RunConfig& config, std::unique_ptr<conditioning::LearningModel> model)
    : config_(config),
      calendar_(config.calendar()),
      unit_(config.conditioning, config.learning.pass, model ? std::move(model) : make_run_model(config),
            config.learning.explore),
      planner_(config.sim.world, planning_bounds(config), config.sim.robot.radius, config.planner),
      follower_(config.follower),
      trip_(config.missions),
      next_tick_(std::ceil(config.start())) {
  assert(!find_problem(config));
  assert(unit_.model().grid() == config.grid);
  if (config.missions.route_driver == RouteDriver::kThesis && !config.missions.route.empty()) {
    driver_planner_.emplace(config.sim.world, planning_bounds(config), config.sim.robot.radius,
                            thesis_driver_config(config));
  }
  unit_.set_listener(this);
  start_afresh(config.start());
}

Navigator::~Navigator() = default;

void Navigator::start_afresh(double t) {
  sim_.emplace(config_.sim, config_.seed, calendar_, t);
  unit_.reset_robot_track();
  follower_ = planning::PathFollower(config_.follower);
  clear_temporary_obstacles();
  next_tick_ = std::ceil(t);
  second_events_.clear();
  has_path_ = false;
  planned_key_.reset();
  learned_dirty_ = true;
  replan_wanted_ = false;
  path_touched_ = false;
  new_layer_ = false;
  last_position_ = sim_->true_pose().p_W;
  motion_time_ = sim_->time();
}

void Navigator::drive_route(bool on) {
  driving_route_ = on;
  learned_dirty_ = true;  // the planner now in use takes the hour's V afresh
}

void Navigator::clear_temporary_obstacles() {
  planner_.clear_temporary_obstacles();
  if (driver_planner_) driver_planner_->clear_temporary_obstacles();
}

// --- the conditioning tick, once a simulated second ---

void Navigator::on_update(const conditioning::Update& update) {
  ++today_.updates;
  if (update.map_key == planned_key_) {
    learned_dirty_ = true;
    for (const Eigen::Vector2d& p : follower_.remaining()) {
      if (config_.grid.cell_of(p) == update.cell) {
        (config_.missions.replan_hysteresis > 0.0 ? path_touched_ : replan_wanted_) = true;
        break;
      }
    }
  }
  if (observer_ != nullptr) observer_->on_update(update);
}

void Navigator::record_events() {
  for (const conditioning::Event& event : sim_->events()) {
    today_.count(event.type);
    // A wheel drop marks the edge as a bump marks an obstacle; depth events mark nothing.
    if (event.type != EventType::kApproach && event.type != EventType::kApproached)
      mark_temporary_obstacle(event);
    second_events_.push_back(event);
  }
}

// Where the bumper closed, from the pose when sensed, as a navigation stack's bumper layer marks it.
void Navigator::mark_temporary_obstacle(const conditioning::Event& event) {
  planning::GridPlanner& p = planner_in_use();
  if (p.config().bump_radius <= 0.0) return;
  p.add_temporary_obstacle(conditioning::event_position(event.robot, event.type, config_.conditioning),
                           p.config().bump_radius);
}

// Ticks at every whole second that time has reached.
void Navigator::tick_due() {
  while (sim_->time() + 1e-9 >= next_tick_) tick_at(next_tick_);
}

void Navigator::tick_at(double t) {
  const WeekTime now = calendar_.at(t);
  if (observer_ != nullptr && now.absolute_hour() != observed_hour_) {
    observed_hour_ = now.absolute_hour();
    observer_->on_hour(now, config_.learns() ? unit_.cost_map(now)
                                             : conditioning::CostMap{config_.grid, {}, now.hour(), {}, ""});
  }
  placed_.clear();
  for (const conditioning::Event& event : second_events_) {
    const conditioning::Placement placed =
        conditioning::place_event(event, sim_->pose(), config_.conditioning, config_.grid);
    if (placed.cell) placed_.emplace_back(event.type, *placed.cell);
    if (observer_ != nullptr) observer_->on_event({event, now, placed});
  }
  trip_.on_tick(t, sim_->true_pose().p_W, placed_);
  if (config_.learns()) {
    const conditioning::TickReport report = unit_.tick({now, sim_->pose(), second_events_});
    today_.off_grid_events += report.off_grid_events;
  }
  second_events_.clear();
  next_tick_ = t + 1.0;
  check_stop(t);
}

void Navigator::check_stop(double t) {
  if (observer_ != nullptr) observer_->on_progress(t, today_);
  if (stop_ != nullptr && stop_->load(std::memory_order_relaxed)) interrupted_ = true;
}

// --- planning ---

std::int64_t Navigator::map_key_now() const { return unit_.model().map_key(sim_->now()); }

planning::GridPlanner& Navigator::planner_in_use() {
  return driving_route_ && driver_planner_ ? *driver_planner_ : planner_;
}

void Navigator::refresh_learned_cost() {
  if (!config_.learns()) return;
  const WeekTime now = sim_->now();
  planned_key_ = unit_.model().map_key(now);
  planned_hour_ = now.absolute_hour();
  planner_in_use().set_learned_cost(unit_.cost_map(now), config_.conditioning.lambda_present);
  learned_dirty_ = false;
}

bool Navigator::plan_to(const Pose2& goal) {
  goal_ = goal;
  // Exploration lowers costs as time passes, without an update: the map is read again every hour.
  const bool explore_due =
      config_.learning.explore.after_s > 0.0 && sim_->now().absolute_hour() != planned_hour_;
  if (learned_dirty_ || (config_.learns() && (map_key_now() != planned_key_ || explore_due)))
    refresh_learned_cost();
  planning::GridPlanner& p = planner_in_use();
  planning::PlanResult result = p.plan(sim_->pose().p_W, goal.p_W);
  ++plans_;
  replan_wanted_ = false;
  new_layer_ = false;
  has_path_ = result.ok();
  if (!has_path_) return false;
  if (&p != &planner_) result.path = planning::pull_taut(p, result.path);
  if (config_.missions.replan_hysteresis > 0.0) {
    // The cost of each tail of the path, to compare the path ahead with itself later.
    cost_ahead_.assign(result.path.size(), 0.0);
    for (std::size_t k = result.path.size() - 1; k-- > 0;)
      cost_ahead_[k] = cost_ahead_[k + 1] + p.cost_along(std::span(result.path).subspan(k, 2));
  }
  path_touched_ = false;
  follower_.set_path(std::move(result.path));
  return true;
}

bool Navigator::path_ahead_rose() {
  const std::span<const Eigen::Vector2d> ahead = follower_.remaining();
  if (ahead.empty()) return false;
  if (learned_dirty_) refresh_learned_cost();
  const double planned = cost_ahead_[cost_ahead_.size() - ahead.size()];
  return planner_in_use().cost_along(ahead) > planned * (1.0 + config_.missions.replan_hysteresis);
}

double Navigator::shortest(const Pose2& from, const Pose2& to) {
  planner_.clear_learned_cost();
  const planning::PlanResult result = planner_.plan(from.p_W, to.p_W);
  learned_dirty_ = true;  // the learned cost must be stamped again before the next plan
  return result.ok() ? result.length : 0.0;
}

// --- driving ---

void Navigator::physics_step(const sim::DriveCommand& command) {
  last_command_ = command;
  sim_->step(command);
  after_motion();
}

void Navigator::physics_run(const sim::DriveCommand& command) {
  const int steps = longest_run();
  if (steps < 2) return physics_step(command);
  last_command_ = command;
  sim_->run(command, steps);
  after_motion();
}

// How many steps a run may take: none of them may reach a tick, the deadline or the goal's tolerance but
// the last, so that the drive sees each when it comes.
int Navigator::longest_run() const {
  const int most = config_.sim.world.free_run_steps;
  if (most < 2) return 1;
  const sim::World& world = sim_->world();
  int steps = most;
  for (int i = 1; i < steps; ++i) {
    const double t = world.time_after(i);
    if (t + 1e-9 >= next_tick_ || t >= deadline_) steps = i;
  }
  if (has_path_) {
    const double reach = steps * world.time_step() * config_.sim.robot.drive.max_speed;
    constexpr double kBelief = 0.05;  // [m] the most the believed pose may drift from the true one in a run
    if ((goal_.p_W - sim_->pose().p_W).norm() - config_.follower.goal_tolerance <= reach + kBelief) return 1;
  }
  return steps;
}

void Navigator::after_motion() {
  const Pose2 pose = sim_->true_pose();
  const Eigen::Vector2d p = pose.p_W;
  today_.distance += (p - last_position_).norm();
  last_position_ = p;
  if (observer_ != nullptr) {
    observer_->on_motion({sim_->time(), sim_->time() - motion_time_, p, config_.sim.robot.radius,
                          sim_->world().people(), pose.theta});
  }
  motion_time_ = sim_->time();
  record_events();
  if (sim_->time() + 1e-9 < next_tick_) return;  // no tick due: most steps
  const std::int64_t hour_before = calendar_.at(next_tick_ - 1.0).absolute_hour();
  tick_due();
  if (calendar_.at(next_tick_ - 1.0).absolute_hour() != hour_before) new_layer_ = true;
}

void Navigator::drive_step() {
  const double second = next_tick_;
  physics_run(has_path_ ? follower_.command(sim_->pose()) : sim::DriveCommand{});
  // Plan again after a reflex, when V changed on the path (by more than the hysteresis) or the hour changed;
  // a robot without a path tries again every second.
  const bool reflex_over = sim_->take_reflex_finished();
  if (path_touched_ && !sim_->reflex_active()) {
    path_touched_ = false;
    replan_wanted_ = path_ahead_rose();
  }
  if (reflex_over ||
      (!sim_->reflex_active() && (replan_wanted_ || new_layer_ || (!has_path_ && next_tick_ != second)))) {
    if (has_path_) ++today_.replans;
    plan_to(goal_);
  }
}

DriveOutcome Navigator::drive_to(const Pose2& goal, double deadline) {
  deadline_ = deadline;
  plan_to(goal);
  while (true) {
    if (interrupted_) return DriveOutcome::kInterrupted;
    if (sim_->time() >= deadline) return has_path_ ? DriveOutcome::kTimedOut : DriveOutcome::kNoPath;
    if (arrived()) return DriveOutcome::kArrived;
    if (config_.missions.give_up_when_hurt && trip_.hurt_repeatedly()) return DriveOutcome::kHurtRepeatedly;
    drive_step();
  }
}

void Navigator::stand_until(double t) {
  while (!interrupted_ && sim_->time() + 1e-9 < t) physics_step({0.0, 0.0});
}

void Navigator::settle(double until) {
  constexpr double kAtRest = 1e-4;  // [m/s] and [rad/s]
  while (!interrupted_ && sim_->time() + 1e-9 < until) {
    const sim::DriveCommand v = sim_->world().robot_velocity();
    if (!sim_->reflex_active() && std::abs(v.v) < kAtRest && std::abs(v.omega) < kAtRest) break;
    physics_step({0.0, 0.0});
  }
  sim_->take_reflex_finished();
}

void Navigator::skip_to(double t) {
  // The first tick after the robot came to rest may see it in a new cell: run it, then only hour changes.
  if (next_tick_ <= t) {
    sim_->skip_to(next_tick_);
    record_events();
    tick_at(next_tick_);
  }
  while (!interrupted_) {
    const double next_hour = std::ceil(next_tick_ / kSecondsPerHour) * kSecondsPerHour;
    if (next_hour > t) break;
    sim_->skip_to(next_hour);
    record_events();
    tick_at(next_hour);
  }
  if (interrupted_) return;
  sim_->skip_to(t);
  record_events();
  next_tick_ = std::max(next_tick_, std::ceil(t));
  last_position_ = sim_->true_pose().p_W;
  motion_time_ = sim_->time();
  check_stop(t);
}

void Navigator::teleport(const Pose2& pose) {
  sim_->teleport(pose);
  unit_.reset_robot_track();  // a carried robot's visit is cut short, not a pass
  last_position_ = sim_->true_pose().p_W;
}

}  // namespace groundhog::mission
