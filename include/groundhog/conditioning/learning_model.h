#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include <Eigen/Core>

#include <groundhog/conditioning/cost_map.h>
#include <groundhog/conditioning/event.h>
#include <groundhog/conditioning/grid.h>
#include <groundhog/conditioning/update.h>
#include <groundhog/core/pose2.h>
#include <groundhog/core/week_time.h>

namespace groundhog::conditioning {

/// The ways of remembering where and when the robot gets hurt (docs/models.md).
enum class ModelKind : std::uint8_t {
  kRescorlaWagner,  ///< the thesis's rule, one cue per cell and hour layer (the default)
  kCompound,        ///< Rescorla-Wagner over compound cues: the place, the place at this hour, ...
  kPearceHall,      ///< per-cue associability following the last trials' surprise
  kDecay,           ///< V falls with time, passed or not (STVL's decaying layer)
  kPermanent,       ///< an event marks its cell for good (STVL's persistent mode)
  kFrequency,       ///< the share of passes with an event, with a Beta prior
  kFremen,          ///< periodic models of the probability of an event (Krajnik et al.'s FreMEn)
  kNone,            ///< nothing learned: the robot plans on its static map alone
  kOracle,          ///< the calendar's own truth: the bound no learner can beat
};

inline constexpr std::array<ModelKind, 9> kAllModelKinds = {
    ModelKind::kRescorlaWagner, ModelKind::kCompound,  ModelKind::kPearceHall,
    ModelKind::kDecay,          ModelKind::kPermanent, ModelKind::kFrequency,
    ModelKind::kFremen,         ModelKind::kNone,      ModelKind::kOracle};

/// The model's name in scenarios and memory files: rescorla_wagner, rw_compound, pearce_hall, decay,
/// permanent, frequency, fremen, none, oracle.
std::string_view model_name(ModelKind kind);
std::optional<ModelKind> parse_model_name(std::string_view name);

/// An event as the conditioning unit hands it to a model: placed in a cell by eq. 4.2.
struct ModelEvent {
  EventType type = EventType::kHitFront;
  CellIndex cell;
  WeekTime time;             ///< the tick's
  Pose2 robot;               ///< the pose eq. 4.2 was applied to
  Eigen::Vector2d position;  ///< eq. 4.2's point [m]
  WeekTime sensed;           ///< when the interpreter raised it
};

/// A pass through a cell with nothing happening: a trial without the US.
struct ModelPass {
  CellIndex cell;
  WeekTime time;  ///< the tick that counts it
  Pose2 robot;    ///< the robot's pose at that tick
};

/// A model of where and when the robot gets hurt. The conditioning unit tells it of events and of passes
/// with nothing happening, and of time passing; the planner asks it for the cost of each cell at a moment.
/// Every change it makes to what it remembers is reported as an Update (the rows of updates.csv).
class LearningModel {
 public:
  explicit LearningModel(const Grid& grid) : grid_(grid) {}
  virtual ~LearningModel() = default;
  LearningModel(const LearningModel&) = delete;
  LearningModel& operator=(const LearningModel&) = delete;

  virtual ModelKind kind() const = 0;
  const Grid& grid() const { return grid_; }

  /// An event of the last second, placed in a cell of the grid.
  virtual void on_event(const ModelEvent& event) = 0;
  /// A pass through a cell where nothing happened (when it counts: PassTiming).
  virtual void on_pass(const ModelPass& pass) = 0;
  /// Time has come to `now`; called once a tick, before the tick's events.
  virtual void on_time(const WeekTime& now) { static_cast<void>(now); }

  /// The cost of each cell at `when`: V in lambda_absent..lambda_present.
  virtual CostMap cost_map(const WeekTime& when) const = 0;
  /// Which map the planner holds: it asks for the map again when the key of the moment differs from the
  /// key it asked at, or an update is reported with that key. A model whose map changes with time within a
  /// key (decay, FreMEn) is seen as it was when last asked.
  virtual std::int64_t map_key(const WeekTime& when) const = 0;
  /// What it holds, for the summary: cells (or cues) stored.
  virtual std::size_t stored_count() const = 0;

  /// Not owned; nullptr to stop reporting. Called synchronously from the on_ functions.
  void set_listener(UpdateListener* listener) { listener_ = listener; }
  /// Updates reported of each kind since construction.
  std::int64_t reported(UpdateKind kind) const { return reported_[static_cast<std::size_t>(kind)]; }

 protected:
  /// Reports a change; its map_key is filled from its time.
  void report(Update update);

 private:
  Grid grid_;
  UpdateListener* listener_ = nullptr;
  std::array<std::int64_t, kUpdateKindCount> reported_{};
};

}  // namespace groundhog::conditioning
