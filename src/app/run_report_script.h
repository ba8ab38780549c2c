#pragma once

#include <string_view>

namespace groundhog::app {

/// The script of a run's report.html: reads the page's data element and drives the V-map viewer and the
/// cell traces (docs/report.md).
extern const std::string_view kRunReportScript;
/// Its style, beside the page's common one.
extern const std::string_view kRunReportStyle;

}  // namespace groundhog::app
