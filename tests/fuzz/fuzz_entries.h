#pragma once

// What each fuzz target does with its bytes, shared by the libFuzzer programs in this folder and by the
// regression test that replays their corpora and saved crashes (tests/reliability/fuzz_regression_test.cpp).
// Each entry returns normally or throws groundhog::InputError for bad input; anything else that escapes (an
// exception of another kind, a broken invariant reported as std::logic_error, a crash) is a bug.

#include <filesystem>
#include <string>

namespace groundhog::fuzz {

/// scenario::parse_scenario on the bytes, as if they were the file `anchor` (relative paths in the text,
/// maps and trajectories, resolve beside it).
void scenario_entry(const std::string& bytes, const std::filesystem::path& anchor);

/// scenario::parse_scenario on a small fixed scenario with the bytes as `--set` arguments, one a line:
/// the override grammar (KEY=VALUE, dotted keys, YAML values, the mappings they make).
void override_entry(const std::string& bytes, const std::filesystem::path& anchor);

/// io::parse_memory on the bytes, or io::parse_model when they name another model (on their own grid, the
/// default configuration); a memory that loads must save and load back to the same memory and text.
void memory_entry(const std::string& bytes);

/// io::decode_map_image on the bytes with a fixed MapMetadata; a grid that decodes must be consistent.
void map_image_entry(const std::string& bytes);

/// io::parse_trajectories on the bytes; the tracks that load must be sorted and finite.
void trajectory_entry(const std::string& bytes);

}  // namespace groundhog::fuzz
