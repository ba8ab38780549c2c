#pragma once

#include <filesystem>

namespace groundhog::app {

/// Replays step 3 of the thesis's corridor experiment through the conditioning unit: two right-bumper hits
/// on the box, a back-off, and one later pass through the hit cell (Fig 5.9). Prints every update and
/// writes the memory to out_dir/memory.txt. Returns the process exit code.
int run_demo(const std::filesystem::path& out_dir);

}  // namespace groundhog::app
