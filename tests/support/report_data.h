#pragma once

// What a report.html's data element holds, read back in tests.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/output_files.h"

namespace groundhog::testing {

/// The JSON of the page's <script type="application/json" id="report-data">; null when it has none.
inline nlohmann::json report_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"report-data\">";
  const std::size_t start = html.find(open);
  if (start == std::string::npos) return nullptr;
  const std::size_t end = html.find("</script>", start);
  return nlohmann::json::parse(html.substr(start + open.size(), end - start - open.size()));
}

}  // namespace groundhog::testing
