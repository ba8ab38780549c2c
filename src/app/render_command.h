#pragma once

#include <memory>
#include <string>
#include <vector>

#include <groundhog/conditioning/learning_model.h>
#include <groundhog/mission/run_config.h>

namespace groundhog::app {

struct RenderOptions {
  std::string memory;
  std::string scenario;
  std::string out;
  std::vector<int> hours;  ///< empty: every hour that has any V
  double pixels_per_metre = 0.0;
  std::string preview;  ///< a scenario to draw before anything runs, into the file `out`
};

/// A memory file of any model, whatever the scenario's learning.model (the thesis rule's in any keying, as it
/// was kept), on the scenario's grid; an InputError naming the file when it does not fit.
std::unique_ptr<conditioning::LearningModel> load_any_memory(const std::string& path, mission::RunConfig run);

/// `groundhog render`: draws V-maps of a saved memory over its scenario's world, without running anything.
/// Everything is read and checked before the first picture is written. Returns the exit code; throws
/// InputError for bad input.
int render_memory(const RenderOptions& options);

/// `groundhog render --preview SCENARIO --out FILE.png`: the world, the places, the calendar objects (each
/// with its window) and the hazards, before anything runs. Returns the exit code; throws InputError.
int render_preview(const RenderOptions& options);

}  // namespace groundhog::app
