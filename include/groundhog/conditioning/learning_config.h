#pragma once

#include <groundhog/conditioning/conditioning_config.h>
#include <groundhog/conditioning/learning_model.h>
#include <groundhog/core/config_problem.h>

namespace groundhog::conditioning {

/// When a pass with nothing happening counts as a trial, for the models that learn from passes.
enum class PassTiming {
  kEnter,  ///< on entering the cell, or sitting in it when the hour changes (the thesis's Algorithm 2)
  kLeave,  ///< on leaving it (or at the hour's end) when no event was placed in it during the visit
};

/// rw_compound: Rescorla-Wagner over the cues present on a trial, the prediction their sum. The saliences'
/// default sum of 1 moves the sum at one hour as the thesis's alpha of 1 moves V (docs/models.md).
struct CompoundConfig {
  double alpha_place = 0.5;         ///< salience of the place, a cue at every hour, 0..1
  double alpha_hour = 0.5;          ///< salience of the place at this hour of the day, 0..1
  double alpha_weekday_hour = 0.0;  ///< salience of the place at this weekday and hour; 0: no such cue
  double beta_absent = 0.3;         ///< learning rate of a pass with nothing happening, (0, 1]
  double forget_below = 1.0;        ///< a cue whose |V| falls below this after a pass is forgotten
};

/// pearce_hall: one cue a cell and hour layer (as conditioning.keying) whose associability follows the
/// surprise of its last trials.
struct PearceHallConfig {
  double salience = 0.5;       ///< S, the intensity of the place and hour, (0, 1]
  double gamma = 0.5;          ///< weight of the last trial's surprise in the associability, (0, 1]
  double initial_alpha = 1.0;  ///< associability of a cue never met, (0, 1]
};

/// How decay lowers V with time.
enum class DecayShape { kExponential, kLinear };

/// decay: one value a cell, raised by events, falling with time whether or not the cell is passed.
struct DecayConfig {
  DecayShape shape = DecayShape::kExponential;
  /// Exponential: the time constant; linear: the time to fall from lambda_present to lambda_absent [s].
  double time_s = 2.0 * kSecondsPerDay;
};

/// frequency: per cell and hour layer (as conditioning.keying), the share of trials with an event.
struct FrequencyConfig {
  double prior_events = 0.0;  ///< a of the Beta(a, b) prior: events imagined before the first trial
  double prior_passes = 1.0;  ///< b: passes with nothing happening imagined before it
};

/// fremen: per cell, the probability of an event as a function of week time.
struct FremenConfig {
  int order = 2;  ///< k, the periodic components kept, 0 (the mean alone) .. 3
  /// The longest period considered [s]: the simulated week of five days; its harmonics and the day's are
  /// the other candidates.
  double week_s = 5.0 * kSecondsPerDay;
};

/// Whether and how the cost of cells not tried for long is lowered, so that the planner tries them again.
struct ExploreConfig {
  double after_s = 0.0;  ///< a cell not passed nor hurt in at this hour of the day for this long [s]; 0: off
  double scale = 0.5;    ///< ... costs this share of its V, 0..1
};

/// Which model remembers, and the options every model shares; the thesis's rule and placement stay in
/// ConditioningConfig.
struct LearningConfig {
  ModelKind model = ModelKind::kRescorlaWagner;
  PassTiming pass = PassTiming::kEnter;
  /// rescorla_wagner: a second event of one type in one cell within this time of the first counted is
  /// not counted again (the thesis's future work, 6); 0 counts every event [s].
  double refractory_s = 0.0;
  CompoundConfig compound;
  PearceHallConfig pearce_hall;
  DecayConfig decay;
  FrequencyConfig frequency;
  FremenConfig fremen;
  ExploreConfig explore;
};

/// The first thing wrong with the learning options, or none.
ConfigProblem find_problem(const LearningConfig& config);

}  // namespace groundhog::conditioning
