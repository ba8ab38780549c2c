#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <groundhog/core/week_time.h>
#include <groundhog/render/image.h>

namespace groundhog::render {

/// What one simulated weekday came to, as the learning curve plots it.
struct DayRow {
  std::int64_t day = 0;  ///< 0-based index of the simulated weekday; the axis counts from 1
  Weekday weekday = Weekday::kMonday;
  int bumps = 0;       ///< bumper events
  int dangers = 0;     ///< "I am in danger" events
  int errands_ok = 0;  ///< errands done
  int errands = 0;     ///< errands set
  int timeouts = 0;    ///< errands given up: not done in their time
};

struct LearningCurveStyle {
  int width = 960;   ///< [px]
  int height = 760;  ///< [px], shared by the panels
  std::string title = "Learning curve";
};

/// One panel of a learning curve: its plot area and the counts at its bottom and top edges.
struct LearningCurvePanel {
  std::string name;  ///< what it counts: "bumps", "dangers", "errands"
  PixelRect plot;
  double y_bottom = 0.0;  ///< [count] at the plot's bottom edge, a little below 0
  double y_top = 0.0;     ///< [count] at its top edge
};

/// A rendered learning curve and where its panels are, so that tests and tools can probe pixels.
struct LearningCurvePicture {
  Image image;
  std::vector<LearningCurvePanel> panels;  ///< top to bottom: bumps, dangers, errands
};

/// Bumps, dangers, and errands done with time-outs per weekday, each kind in a panel of its own with its own
/// y scale, stacked over one shared day axis: lines with markers, ticks, axis labels and a legend for each
/// panel. An optional baseline run (the same fields, say with learning off) is drawn dashed in lighter
/// shades of the same colours and labelled "(baseline)"; a panel's scale covers both runs. Rows may come in
/// any order; the axes never collapse, even for one day or all zeros.
LearningCurvePicture render_learning_curve(std::span<const DayRow> days,
                                           std::span<const DayRow> baseline = {},
                                           const LearningCurveStyle& style = {});

}  // namespace groundhog::render
