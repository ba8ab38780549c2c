#pragma once

#include <array>
#include <complex>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include <groundhog/conditioning/conditioning_config.h>
#include <groundhog/conditioning/learning_config.h>
#include <groundhog/conditioning/learning_model.h>

namespace groundhog::conditioning {

/// The share of trials with an event per cell and hour layer (keyed as conditioning.keying), FreMEn's
/// mean model: p = (e + a) / (e + n + a + b) with the Beta(a, b) prior, cost lambda_present * p. A cell is
/// stored from its first event in a layer; passes count only in stored cells (a cell never hurt costs 0).
/// Several events in one cell at one tick are one event trial, reported once.
class FrequencyModel final : public LearningModel {
 public:
  struct Counts {
    std::int64_t events = 0;  ///< e, trials with an event (>= 1 once stored)
    std::int64_t passes = 0;  ///< n, passes with nothing happening
    friend bool operator==(const Counts& a, const Counts& b) {
      return a.events == b.events && a.passes == b.passes;
    }
  };
  /// (layer, linear cell index): layers in order, then cells row-major.
  using Key = std::pair<int, std::int64_t>;

  /// Both configurations must be sound.
  FrequencyModel(const ConditioningConfig& config, const FrequencyConfig& frequency, const Grid& grid);

  ModelKind kind() const override { return ModelKind::kFrequency; }
  void on_event(const ModelEvent& event) override;
  void on_pass(const ModelPass& pass) override;
  CostMap cost_map(const WeekTime& when) const override;
  std::int64_t map_key(const WeekTime& when) const override { return layer_of(when); }
  std::size_t stored_count() const override { return counts_.size(); }

  LayerKeying keying() const { return config_.keying; }
  /// 0..23 under hour-of-day keying, weekday * 24 + hour under weekday keying.
  int layer_of(const WeekTime& when) const;
  int layer_count() const { return conditioning::layer_count(config_.keying); }
  /// lambda_present * p of a cell's counts.
  double cost(const Counts& counts) const;
  /// The cost of a cell in a layer; 0 for a cell never hurt there.
  double v(int layer, CellIndex cell) const;
  const std::map<Key, Counts>& counts() const { return counts_; }
  /// Sets a cell's counts, for loading: layer in range, the cell on the grid, events >= 1, passes >= 0.
  void restore(int layer, CellIndex cell, Counts counts);

 private:
  Update change(UpdateKind kind, const WeekTime& time, int layer, CellIndex cell) const;

  ConditioningConfig config_;
  FrequencyConfig frequency_;
  std::map<Key, Counts> counts_;
  // The tick of the last event trial counted [s since midnight of day 0], and where, so that several events
  // of one tick in one cell are one trial.
  double last_trial_s_ = -1.0;
  std::vector<Key> last_trial_cells_;
};

/// FreMEn (Krajnik et al., IEEE T-RO 2017): per cell, the probability of an event as a function of time,
/// p(t) = p0 + sum over the `order` strongest periods T of 2 |g_T| cos(2 pi t / T + arg g_T), where p0 is the
/// share of observations that were events and g_T = (1/n) sum (s - p0) exp(-i 2 pi t / T) over observations
/// s (1 an event, 0 a pass) at t. It keeps, per period, A = sum s exp(-i w t) and B = sum exp(-i w t), so
/// that g_T = (A - p0 B) / n is exact with the mean of all observations. A cell is stored from its first
/// event. Cost lambda_present * clamp(p(t), 0, 1); map_key is the absolute hour.
class FremenModel final : public LearningModel {
 public:
  static constexpr int kMaxPeriods = 6;
  struct Cell {
    std::int64_t observations = 0;                      ///< n
    std::int64_t events = 0;                            ///< observations that were events
    std::array<std::complex<double>, kMaxPeriods> a{};  ///< sum of s exp(-i w t) per period
    std::array<std::complex<double>, kMaxPeriods> b{};  ///< sum of exp(-i w t) per period
    friend bool operator==(const Cell&, const Cell&) = default;
  };

  /// Both configurations must be sound.
  FremenModel(const ConditioningConfig& config, const FremenConfig& fremen, const Grid& grid);

  ModelKind kind() const override { return ModelKind::kFremen; }
  void on_event(const ModelEvent& event) override;
  void on_pass(const ModelPass& pass) override;
  CostMap cost_map(const WeekTime& when) const override;
  std::int64_t map_key(const WeekTime& when) const override { return when.absolute_hour(); }
  std::size_t stored_count() const override { return cells_.size(); }

  /// The candidate periods [s]: the day, its halves and thirds, the week (week_s), its halves and thirds,
  /// without repeats.
  const std::vector<double>& periods() const { return periods_; }
  /// g_T of each period for a cell.
  std::vector<std::complex<double>> spectrum(const Cell& cell) const;
  /// p(t), clamped to 0..1, at t [s since midnight of day 0].
  double probability(const Cell& cell, double t) const;
  /// lambda_present * p of a cell at a moment; 0 for a cell never hurt.
  double v(CellIndex cell, const WeekTime& when) const;
  /// The cells by linear index, so in row-major order.
  const std::map<std::int64_t, Cell>& cells() const { return cells_; }
  /// Sets a cell, for loading: on the grid, 1 <= events <= observations.
  void restore(CellIndex cell, const Cell& state);

 private:
  void observe(Cell& cell, double t, bool event) const;

  ConditioningConfig config_;
  FremenConfig fremen_;
  std::vector<double> periods_;
  std::map<std::int64_t, Cell> cells_;
};

/// FreMEn's candidate periods for week_s [s]: 86400, 43200, 28800, week_s, week_s / 2, week_s / 3, each once.
std::vector<double> fremen_periods(double week_s);

}  // namespace groundhog::conditioning
