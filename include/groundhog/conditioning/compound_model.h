#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include <groundhog/conditioning/conditioning_config.h>
#include <groundhog/conditioning/learning_config.h>
#include <groundhog/conditioning/learning_model.h>

namespace groundhog::conditioning {

/// The cues a trial in a cell presents: the place (at every hour), the place at this hour of the day, and
/// the place at this weekday and hour.
enum class CueKind : std::uint8_t { kPlace, kHour, kWeekdayHour };

/// One cue of a cell.
struct Cue {
  CueKind kind = CueKind::kPlace;
  int hour = 0;                        ///< of kHour and kWeekdayHour cues, 0..23
  Weekday weekday = Weekday::kMonday;  ///< of kWeekdayHour cues

  friend bool operator==(const Cue&, const Cue&) = default;
};

/// A stored cue with its cell and V, as the memory file lists them.
struct StoredCue {
  Cue cue;
  CellIndex cell;
  double v = 0.0;
};

/// rw_compound: Rescorla-Wagner over the compound of cues present on a trial in a cell (docs/models.md).
/// The prediction is the sum of the present cues' V, and each present cue moves by
/// alpha_i beta (lambda - sum): an event towards lambda_present with its type's beta, a pass towards
/// lambda_absent with beta_absent. V of a cue may go below 0 (a conditioned inhibitor); the cost is the sum
/// clamped to lambda_absent..lambda_present. A cue whose |V| falls below forget_below after a pass is
/// forgotten. Reports one increase, decrease or erase row a cue changed.
class CompoundModel final : public LearningModel {
 public:
  /// Both configurations must be sound.
  CompoundModel(const CompoundConfig& compound, const ConditioningConfig& config, const Grid& grid);

  ModelKind kind() const override { return ModelKind::kCompound; }
  void on_event(const ModelEvent& event) override;
  void on_pass(const ModelPass& pass) override;
  CostMap cost_map(const WeekTime& when) const override;
  std::int64_t map_key(const WeekTime& when) const override;
  std::size_t stored_count() const override;

  const CompoundConfig& compound() const { return compound_; }
  /// Whether trials present cues of this kind: their salience is above 0.
  bool presents(CueKind kind) const { return salience(kind) > 0.0; }
  /// V of a cue of a cell; nothing when it is not stored (V 0).
  std::optional<double> find(const Cue& cue, CellIndex cell) const;
  double v(const Cue& cue, CellIndex cell) const { return find(cue, cell).value_or(0.0); }
  /// Stores a cue's V, for a memory being read: the cell must be on the grid.
  void set(const Cue& cue, CellIndex cell, double v);
  /// Every stored cue: place cues, then hour cues by hour, then weekday-and-hour cues by weekday and hour,
  /// each group's cells row-major.
  std::vector<StoredCue> sorted_cues() const;

 private:
  // Cue tables: the place's, then one an hour, then one a weekday and hour.
  static constexpr int kTableCount = 1 + kHoursPerDay + kWeekdayCount * kHoursPerDay;
  using Table = std::unordered_map<std::int64_t, double>;  // V by the cell's linear index

  static int table_of(const Cue& cue);
  static Cue cue_of_table(int table);
  double salience(CueKind kind) const;
  // The cues a trial presents, those with a salience above 0: at most three, kept off the heap.
  struct Present {
    std::array<Cue, 3> items;
    std::size_t size = 0;
    const Cue* begin() const { return items.data(); }
    const Cue* end() const { return items.data() + size; }
  };
  Present present(const WeekTime& time) const;
  double sum(const Present& cues, std::int64_t linear) const;
  Update change(UpdateKind kind, const WeekTime& time, const Cue& cue, CellIndex cell) const;

  CompoundConfig compound_;
  ConditioningConfig config_;
  std::array<Table, kTableCount> tables_;
};

}  // namespace groundhog::conditioning
