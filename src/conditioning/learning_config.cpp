#include <groundhog/conditioning/learning_config.h>

namespace groundhog::conditioning {

ConfigProblem find_problem(const LearningConfig& c) {
  ConfigCheck check;
  const CompoundConfig& k = c.compound;
  const PearceHallConfig& ph = c.pearce_hall;
  check.in(c.refractory_s, "rescorla_wagner.refractory_s", 0.0, 7.0 * kSecondsPerDay)
      .in(k.alpha_place, "rw_compound.alpha_place", 0.0, 1.0)
      .in(k.alpha_hour, "rw_compound.alpha_hour", 0.0, 1.0)
      .in(k.alpha_weekday_hour, "rw_compound.alpha_weekday_hour", 0.0, 1.0)
      .that(k.alpha_place + k.alpha_hour + k.alpha_weekday_hour > 0.0, &k.alpha_place,
            "rw_compound.alpha_place", "at least one cue must have a salience above 0")
      .in(k.beta_absent, "rw_compound.beta_absent", 0.0, 1.0, true)
      .in(k.forget_below, "rw_compound.forget_below", 0.0, 100.0)
      .in(ph.salience, "pearce_hall.salience", 0.0, 1.0, true)
      .in(ph.gamma, "pearce_hall.gamma", 0.0, 1.0, true)
      .in(ph.initial_alpha, "pearce_hall.initial_alpha", 0.0, 1.0, true)
      .in(c.decay.time_s, "decay.time_s", 1.0, 365.0 * kSecondsPerDay)
      .in(c.frequency.prior_events, "frequency.prior_events", 0.0, 1000.0)
      .in(c.frequency.prior_passes, "frequency.prior_passes", 0.0, 1000.0)
      .that(c.frequency.prior_events + c.frequency.prior_passes > 0.0, &c.frequency.prior_passes,
            "frequency.prior_passes", "the prior needs a weight: prior_events + prior_passes > 0")
      .in(c.fremen.order, "fremen.order", 0, 3)
      .in(c.fremen.week_s, "fremen.week_s", kSecondsPerDay, 28.0 * kSecondsPerDay)
      .in(c.explore.after_s, "explore.after_s", 0.0, 365.0 * kSecondsPerDay)
      .in(c.explore.scale, "explore.scale", 0.0, 1.0);
  return std::move(check).problem();
}

}  // namespace groundhog::conditioning
