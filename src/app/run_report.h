#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <groundhog/conditioning/event.h>
#include <groundhog/conditioning/update.h>
#include <groundhog/core/week_time.h>
#include <groundhog/mission/run_observer.h>
#include <groundhog/scenario/scenario.h>

#include "run_pictures.h"

namespace groundhog::app {

/// report.html (docs/report.md): one self-contained page over a run's outputs — the summary, the learning
/// curve, the V-maps on a day × hour grid stepped by slider or keys with each hour's events beside them, the
/// V of any cell over the run, and the days. It refers to the pictures by relative paths and fetches nothing.
/// Collects the events and updates as the run goes; the same run gives the same page, byte for byte.
class RunReport : public mission::RunObserver {
 public:
  explicit RunReport(const scenario::Scenario& scenario);

  void on_update(const conditioning::Update& update) override;
  void on_event(const mission::PlacedEvent& e) override;
  void on_progress(double t, const mission::DayStats& today) override;

  /// Writes report.html into `folder`, atomically. `summary` is summary.json's content.
  void write(const std::filesystem::path& folder, const nlohmann::ordered_json& summary,
             const std::vector<mission::DayStats>& days, const std::vector<DrawnVMap>& vmaps) const;

 private:
  struct EventRow {
    std::int64_t day;  // 0-based, of the tick that read it
    int hour;          // of that tick: the hour whose V-map marks it
    double sensed_s;   // [s] of the day when sensed
    conditioning::EventType type;
    std::optional<conditioning::CellIndex> cell;
  };
  struct UpdateRow {
    double time_s;  // [s] since midnight of day 0
    int hour;       // -1: a cue of every hour
    int weekday;    // -1: not keyed by weekday
    conditioning::UpdateKind kind;
    int event;  // -1: none
    conditioning::CellIndex cell;
    double v_before;
    double v_after;
  };

  const scenario::Scenario& scenario_;
  std::optional<mission::DayStats> today_;  // the day under way, as last reported
  std::vector<EventRow> events_;
  std::vector<UpdateRow> updates_;
};

}  // namespace groundhog::app
