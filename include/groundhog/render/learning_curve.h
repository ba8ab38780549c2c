#pragma once

#include <cstdint>
#include <span>
#include <string>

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
};

struct LearningCurveStyle {
  int width = 960;   ///< [px]
  int height = 540;  ///< [px]
  std::string title = "Learning curve";
};

/// Bumps, dangers and errands done per weekday, as lines with markers over the days, with axes, ticks, axis
/// labels and a legend. An optional baseline run (the same fields, say with learning off) is drawn dashed
/// in lighter shades of the same colours and labelled "(baseline)". Rows may come in any order; the axes
/// never collapse, even for one day or all zeros.
Image render_learning_curve(std::span<const DayRow> days, std::span<const DayRow> baseline = {},
                            const LearningCurveStyle& style = {});

}  // namespace groundhog::render
