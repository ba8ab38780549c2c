#pragma once

#include <string>
#include <vector>

namespace groundhog::app {

struct RenderOptions {
  std::string memory;
  std::string scenario;
  std::string out;
  std::vector<int> hours;  ///< empty: every hour that has any V
  double pixels_per_metre = 0.0;
};

/// `groundhog render`: draws V-maps of a saved memory over its scenario's world, without running anything.
/// Everything is read and checked before the first picture is written. Returns the exit code; throws
/// InputError for bad input.
int render_memory(const RenderOptions& options);

}  // namespace groundhog::app
