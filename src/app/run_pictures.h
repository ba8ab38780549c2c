#pragma once

#include <filesystem>
#include <vector>

#include <groundhog/io/days_file.h>
#include <groundhog/mission/hour_recorder.h>
#include <groundhog/mission/run_observer.h>
#include <groundhog/mission/weekday_runner.h>
#include <groundhog/render/learning_curve.h>
#include <groundhog/render/time_lapse_writer.h>
#include <groundhog/render/v_map.h>
#include <groundhog/scenario/scenario.h>

namespace groundhog::app {

/// A V-map a run drew, and how its pixels map to the world, so that a report can tell the cell under a click.
struct DrawnVMap {
  std::int64_t day = 0;  ///< 0-based
  Weekday weekday = Weekday::kMonday;
  int hour = 0;
  std::string file;  ///< relative to the run's folder, '/'-separated
  int width = 0;     ///< [px]
  int height = 0;    ///< [px]
  render::ViewTransform transform;
  render::PixelRect plot;
};

/// The pictures of a run (docs/pictures.md): at the end of each weekday a V-map for every hour that has any
/// V (or the hours the scenario names), as vmaps/day<D>_<Weekday>_h<HH>.png, each with that hour's trail and
/// events; days.png, the learning curve, at the end; and optionally a time-lapse video of one day.
class RunPictures : public mission::RunObserver {
 public:
  RunPictures(const std::filesystem::path& folder, const scenario::Scenario& scenario,
              const mission::WeekdayRunner& runner);

  void on_event(const mission::PlacedEvent& e) override;
  void on_progress(double t, const mission::DayStats& today) override;
  void on_day_end(const mission::DayStats& day) override;

  /// Draws days.png from the days run, with a baseline run's days if given.
  void finish(const std::vector<mission::DayStats>& days, const std::vector<io::DayRecord>& baseline);

  /// Wall time spent drawing and encoding [s].
  double seconds() const { return seconds_; }
  /// The V-maps written, in the order drawn.
  const std::vector<DrawnVMap>& vmaps() const { return drawn_; }

 private:
  void draw_hour(const mission::DayStats& day, int hour);
  // A V-map of a layer with the trail and events of an hour of today.
  // The cost map of `when` with what was there in its hour.
  render::VMapPicture draw(const WeekTime& when, std::span<const sim::BoxState> boxes,
                           std::span<const sim::PersonState> people, const Pose2& robot) const;
  void film(double t);

  std::filesystem::path folder_;
  const scenario::Scenario& scenario_;
  const mission::WeekdayRunner& runner_;
  WorkCalendar calendar_;
  mission::HourRecorder hours_;
  render::TimeLapseWriter video_;
  double next_frame_ = 0.0;
  bool video_failed_ = false;
  double seconds_ = 0.0;
  std::vector<DrawnVMap> drawn_;
};

}  // namespace groundhog::app
