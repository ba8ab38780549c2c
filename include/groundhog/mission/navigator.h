#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <groundhog/conditioning/conditioning_unit.h>
#include <groundhog/conditioning/learning_model.h>
#include <groundhog/mission/run_config.h>
#include <groundhog/mission/run_observer.h>
#include <groundhog/mission/trip_watch.h>
#include <groundhog/planning/grid_planner.h>
#include <groundhog/planning/path_follower.h>
#include <groundhog/sim/simulation.h>

namespace groundhog::mission {

/// How driving to a goal ended. Expected outcomes, not errors.
enum class DriveOutcome {
  kArrived,
  kTimedOut,
  kNoPath,
  kHurtRepeatedly,  ///< given up: the same hurt again and again in one place (MissionConfig)
  kInterrupted,
};

/// The run's model with nothing learned yet: the configured one, the oracle reading the run's calendar.
std::unique_ptr<conditioning::LearningModel> make_run_model(const RunConfig& config);

/// One robot driving in its world, the loop of the thesis's Fig 4.6: each physics step senses and
/// interprets (Simulation), buffers the events, and at every whole second the conditioning unit reads them
/// and the robot's pose (Algorithms 1 and 2); the path planner plans over the current hour's V-map and
/// plans again after a reflex, when V changes on the path ahead (MissionConfig::replan_hysteresis), when the
/// hour changes, and once a second while it has no path. What it drives through is counted in today() (bumps,
/// dangers, approaches, distance, replans, updates, off-grid events); the caller counts errands and starts
/// days.
class Navigator : conditioning::UpdateListener {
 public:
  /// `model` continues what a saved model learned; its kind, grid (and keying) must be the configuration's.
  /// Without one the configured model starts with nothing learned. The world is built at
  /// config.start_time.
  explicit Navigator(const RunConfig& config, std::unique_ptr<conditioning::LearningModel> model = nullptr);
  ~Navigator() override;
  Navigator(const Navigator&) = delete;
  Navigator& operator=(const Navigator&) = delete;

  /// Not owned; may be nullptr.
  void set_observer(RunObserver* observer) { observer_ = observer; }
  /// When `stop` becomes true the navigator finishes the current second and reports interrupted().
  void set_stop(const std::atomic<bool>* stop) { stop_ = stop; }
  bool interrupted() const { return interrupted_; }

  /// Starts afresh at t [s], as after a night on the charger: the world built anew (the robot on its start
  /// pose, the boxes at their first placements), the robot's track, path and bump marks forgotten; only the
  /// memory carries over.
  void start_afresh(double t);
  /// Route legs are driven by the scenario's route driver (the thesis's, when it names one).
  void drive_route(bool on);
  /// Forgets the short-lived obstacles that bumps marked (what was bumped into on an earlier trip may have
  /// gone).
  void clear_temporary_obstacles();

  /// Plans from where the robot believes it is to the goal; false when there is no path.
  bool plan_to(const Pose2& goal);
  /// One physics step along the path (standing still without one), with the events, ticks and the
  /// replanning that follow it.
  void drive_step();
  /// The robot has reached the goal and no reflex drives it.
  bool arrived() const { return has_path_ && follower_.reached() && !sim_->reflex_active(); }
  /// The follower has come to the end of the last path planned (a reflex may still drive the robot).
  bool path_end_reached() const { return follower_.reached(); }
  /// Drives to the goal until it is reached, the clock reaches `deadline` [s], or (as the missions say) the
  /// trip has been hurt repeatedly.
  DriveOutcome drive_to(const Pose2& goal, double deadline);
  /// Stands until t [s] (or until interrupted), a physics step at a time.
  void stand_until(double t);
  /// Brings the robot to rest, stepping no later than `until` [s].
  void settle(double until);
  /// Jumps to t [s] without physics: the robot stays where it is, so the only ticks that can change
  /// anything are the first one (the robot may have come to rest in a new cell) and those at hour changes,
  /// which are run at their exact times.
  void skip_to(double t);
  /// Carries the robot to a pose (a stuck robot brought to its dock).
  void teleport(const Pose2& pose);
  /// A trip starts (an errand, a route leg): what it goes through is watched from here.
  void begin_trip() { trip_.begin(); }
  /// Why the trip begun last, having run out of time, did (TripWatch::why_timed_out).
  ErrandStatus why_timed_out() const { return trip_.why_timed_out(); }
  /// The static map's shortest path length between two places [m], ignoring what was learned; 0 if none.
  double shortest(const Pose2& from, const Pose2& to);

  /// What today has come to while driving; the caller resets it at the start of a day and adds errands.
  DayStats& today() { return today_; }
  const DayStats& today() const { return today_; }
  /// Plans made since construction (replans and new goals), for benchmarks.
  std::int64_t plans() const { return plans_; }
  /// The follower's command in the last step, before reflexes and the base's limits.
  const sim::DriveCommand& last_command() const { return last_command_; }
  double time() const { return sim_->time(); }
  /// The reference is valid until the next start_afresh().
  sim::Simulation& simulation() { return *sim_; }
  const sim::Simulation& simulation() const { return *sim_; }
  const conditioning::LearningModel& model() const { return unit_.model(); }

 private:
  void on_update(const conditioning::Update& update) override;
  // One physics step with the events and ticks it brings, no planning.
  void physics_step(const sim::DriveCommand& command);
  // One step, or a run of them (WorldConfig::free_run_steps) where nothing it must see can happen in it.
  void physics_run(const sim::DriveCommand& command);
  int longest_run() const;
  void after_motion();
  void record_events();
  void mark_temporary_obstacle(const conditioning::Event& event);
  void tick_due();
  void tick_at(double t);
  void check_stop(double t);
  std::int64_t map_key_now() const;
  planning::GridPlanner& planner_in_use();
  void refresh_learned_cost();
  // Whether the path ahead costs more than replan_hysteresis above what it cost when planned.
  bool path_ahead_rose();

  RunConfig config_;
  WorkCalendar calendar_;
  std::optional<sim::Simulation> sim_;
  conditioning::ConditioningUnit unit_;
  planning::GridPlanner planner_;
  std::optional<planning::GridPlanner> driver_planner_;  // the thesis's route driver's, when it drives
  planning::PathFollower follower_;
  TripWatch trip_;
  std::vector<std::pair<conditioning::EventType, conditioning::CellIndex>> placed_;  // this tick's events
  RunObserver* observer_ = nullptr;
  const std::atomic<bool>* stop_ = nullptr;
  bool interrupted_ = false;
  bool driving_route_ = false;

  double next_tick_;  // [s] the next whole second at which the conditioning unit ticks
  std::vector<conditioning::Event> second_events_;
  Pose2 goal_;
  double deadline_ = 0.0;  // [s] the drive's; a run ends before it
  bool has_path_ = false;
  std::optional<std::int64_t> planned_key_;  // the model's map key when the learned cost was last set
  std::int64_t planned_hour_ = -1;           // and the absolute hour then
  bool learned_dirty_ = true;
  bool replan_wanted_ = false;      // V changed on the path ahead
  bool path_touched_ = false;       // ... and the hysteresis decides whether that is worth a new plan
  std::vector<double> cost_ahead_;  // [m-equivalent] of each tail of the path, when planned
  bool new_layer_ = false;          // the hour changed: plan over its layer
  Eigen::Vector2d last_position_;
  double motion_time_ = 0.0;         // [s] of the last motion an observer was told of
  std::int64_t observed_hour_ = -1;  // the absolute hour an observer was last given the cost map of
  sim::DriveCommand last_command_;
  DayStats today_;
  std::int64_t plans_ = 0;
};

}  // namespace groundhog::mission
