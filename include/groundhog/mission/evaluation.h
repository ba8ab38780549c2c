#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <groundhog/conditioning/ground_truth.h>
#include <groundhog/mission/run_config.h>
#include <groundhog/mission/run_observer.h>

namespace groundhog::mission {

/// Proxemic distances of the social-navigation benchmarks (Hall's intimate and personal spaces), measured
/// between the robot's outline and a person's [m].
inline constexpr double kIntimateDistance = 0.45;
inline constexpr double kPersonalDistance = 1.2;

/// Whether an event hurts the robot: a bump, a danger, "something approaches me" (not the robot's own
/// approach).
bool hurts(conditioning::EventType type);

/// A model's cost maps scored against the calendar's truth: each sample is a cell of an hour, predicted with
/// p = V / lambda_present of the map held at the hour's start, true when harm was there in that hour.
class PredictionScore {
 public:
  void add(double p, bool harm);
  void add(const PredictionScore& other);

  std::int64_t samples() const { return samples_; }
  std::int64_t positives() const { return positives_; }
  /// Mean of (p - truth)^2; none without samples.
  std::optional<double> brier() const;
  /// The probability that a harmful sample is predicted above a harmless one, ties counting half (the
  /// Mann-Whitney form of the ROC AUC); none without both kinds of samples.
  std::optional<double> auc() const;

 private:
  struct Counts {
    std::int64_t harm = 0;
    std::int64_t harmless = 0;
  };
  std::map<double, Counts> by_p_;  // p -> samples at it: exact ranks with ties, in memory the distinct p's
  std::int64_t samples_ = 0;
  std::int64_t positives_ = 0;
  double squared_error_ = 0.0;
};

/// How close the robot came to people in a stretch of time.
struct PeopleExposure {
  std::optional<double> min_gap;  ///< the least distance between the robot's and a person's outlines [m]
  double within_intimate = 0.0;   ///< time with a person nearer than kIntimateDistance [s]
  double within_personal = 0.0;   ///< time with a person nearer than kPersonalDistance [s]

  void add(const PeopleExposure& other);
};

/// What the evaluation found of one simulated weekday.
struct DayEvaluation {
  std::int64_t day = 0;  ///< 0-based calendar day
  Weekday weekday = Weekday::kMonday;
  int hurt = 0;  ///< bumps, dangers and "something approaches me"
  PeopleExposure people;
  PredictionScore prediction;
};

/// One calendar object (a box at one placement, a hazard, a crowd flow, a replay's region) over the run.
struct HarmEvaluation {
  std::string name;
  int days_present = 0;  ///< days on which it was there in some hour
  /// The first and last of them (0-based calendar days); none if it never was.
  std::optional<std::int64_t> first_day, last_day;
  int hurt = 0;       ///< hurt events placed in its cells while it was there
  int days_hurt = 0;  ///< of its days, those on which it hurt the robot
  /// Of its days, how many passed before the first from which on it never hurt the robot again; none when
  /// it hurt on its last day in the run.
  std::optional<int> days_until_avoided;
  /// The first day (0-based calendar day) after its last day, when the run goes on past it.
  std::optional<std::int64_t> gone_day;
  /// Days from gone_day before the robot's centre is in its cells again in the hours it used to be there;
  /// none if never in the run.
  std::optional<int> days_until_reused;
  /// Driven length beyond the static map's shortest of the errands done that started in its former hours,
  /// from gone_day until the day its cells are used again (or the run's end) [m].
  double detour_after_gone = 0.0;
};

/// Scores a run as the evaluation of docs/evaluation.md says: hurt per day and per calendar object, closeness
/// to people, and the model's cost maps against the calendar's truth over the cells the robot can reach, in
/// the hours of the day its errands are scheduled.
class RunEvaluation : public RunObserver {
 public:
  /// `reachable`: per conditioning cell (row-major), whether the robot can reach it from its dock.
  RunEvaluation(const RunConfig& config, const std::vector<bool>& reachable);

  void on_event(const PlacedEvent& event) override;
  void on_errand(const ErrandRecord& record) override;
  void on_day_end(const DayStats& day) override;
  void on_motion(const MotionSample& sample) override;
  void on_hour(const WeekTime& start, const conditioning::CostMap& map) override;

  /// The days completed, in order.
  const std::vector<DayEvaluation>& days() const { return days_; }
  /// The days under way, as far as they went (for an interrupted run).
  std::vector<DayEvaluation> unfinished() const;
  /// Each calendar object as of now.
  std::vector<HarmEvaluation> harms() const;
  /// The hours of the day that are scored, ascending.
  const std::vector<int>& scored_hours() const { return scored_hours_; }
  std::int64_t reachable_cells() const { return static_cast<std::int64_t>(reachable_.size()); }

 private:
  struct Harm {
    explicit Harm(conditioning::GroundTruth t) : truth(std::move(t)) {}
    conditioning::GroundTruth truth;
    std::vector<bool> ever;                  // per cell: in it at some hour it was there
    std::array<bool, kHoursPerDay> hours{};  // hours of the day it was there in
    std::vector<std::int64_t> cells_now;     // linear, sorted: this hour's
    std::int64_t last_day = -1;              // last day it was there
    std::map<std::int64_t, int> hurt_by_day;
    std::map<std::int64_t, double> detour_by_day;  // from the day after it was last there
    std::optional<std::int64_t> first_used_after;  // first day after last_day with its cells used
    std::vector<std::int64_t> present_days;        // ascending
  };

  bool scored(int hour) const;
  // The day's record, begun (and each calendar object's presence that day found) when first asked.
  DayEvaluation& day(const WeekTime& time);

  RunConfig config_;
  WorkCalendar calendar_;
  std::vector<std::int64_t> reachable_;  // the reachable cells' linear indices, ascending
  std::vector<Harm> harms_;
  std::vector<int> scored_hours_;
  std::vector<double> p_;       // scratch, per cell: the hour's prediction, 0 but where set
  std::vector<char> harmful_;   // scratch, per cell: harm in the hour, 0 but where set
  std::int64_t first_day_ = 0;  // the run's days, 0-based calendar days
  std::int64_t last_day_ = 0;
  std::vector<DayEvaluation> days_;
  std::map<std::int64_t, DayEvaluation> open_;  // begun, not ended; the night after the last has one too
};

/// Per conditioning cell (row-major), whether its area holds a planner cell that a plan from `from` can
/// reach past the static world (planning::GridPlanner::reachable_from).
std::vector<bool> reachable_cells(const RunConfig& config, const Eigen::Vector2d& from);

}  // namespace groundhog::mission
