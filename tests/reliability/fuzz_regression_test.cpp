// The fuzz targets' seed corpora and the inputs the fuzzers found, replayed in every build: each loads or
// is refused with an InputError, and nothing else escapes.
#include <algorithm>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <groundhog/core/input_error.h>

#include "../fuzz/fuzz_entries.h"
#include "groundhog_process.h"

namespace groundhog::reliability {
namespace {

namespace fs = std::filesystem;

const fs::path kFuzz = fs::path(GROUNDHOG_SOURCE_DIR) / "tests" / "fuzz";
// Where fuzzed scenarios' relative paths resolve: as in the scenario fuzzer.
const fs::path kAnchor = fs::path(GROUNDHOG_TEST_DATA_DIR) / "invalid" / "fuzz_input.yaml";

using Entry = std::function<void(const std::string&)>;

// Runs one input; true when it loaded, false when it was refused.
bool replay(const fs::path& file, const Entry& entry) {
  try {
    entry(slurp(file));
    return true;
  } catch (const InputError&) {
    return false;
  }
}

// Every file of a target's seed corpus loads or is refused; the corpus holds some of each.
void replay_corpus(const std::string& target, const Entry& entry) {
  std::vector<fs::path> files;
  for (const auto& item : fs::directory_iterator(kFuzz / "corpus" / target)) files.push_back(item.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 5u);
  int loaded = 0;
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    bool ok = false;
    EXPECT_NO_THROW(ok = replay(file, entry));
    loaded += ok ? 1 : 0;
  }
  EXPECT_GT(loaded, 0) << "the corpus should hold valid inputs to start from";
  EXPECT_LT(loaded, static_cast<int>(files.size())) << "and invalid ones";
}

void scenario(const std::string& bytes) { fuzz::scenario_entry(bytes, kAnchor); }

// The seed corpora.
TEST(FuzzCorpus, ScenarioSeedsLoadOrAreRefused) { replay_corpus("scenario", scenario); }
TEST(FuzzCorpus, MemorySeedsLoadOrAreRefused) { replay_corpus("memory", fuzz::memory_entry); }
TEST(FuzzCorpus, MapImageSeedsLoadOrAreRefused) { replay_corpus("map_image", fuzz::map_image_entry); }
TEST(FuzzCorpus, TrajectorySeedsLoadOrAreRefused) { replay_corpus("trajectory", fuzz::trajectory_entry); }

// ---------------------------------------------------------------------------------------------------------
// What the fuzzers and the probes around them found: tests/fuzz/crashes/<target>/. Each is DISABLED_ until
// src/ is fixed; the comment says where and why.

// The message an input is refused with, or "" when it loads.
std::string refusal(const fs::path& file, const Entry& entry) {
  try {
    entry(slurp(file));
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

// A grid origin given far from the world, without a size, is refused.
// (Found by the fuzzer: the columns were cast to an integer before the range check, undefined behaviour.)
TEST(FuzzFound, FarGridOriginIsRefused) {
  const std::string message = refusal(kFuzz / "crashes" / "scenario" / "grid_origin_far_away.yaml", scenario);
  EXPECT_NE(message.find("conditioning.grid"), std::string::npos) << "got: '" << message << "'";
}

// A grid whose planning raster would have more cells than a double counts is refused with a sound count.
// (Found by the fuzzer: an infinite count was cast to an integer for the message.)
TEST(FuzzFound, PlanningCellCountIsSound) {
  const std::string message =
      refusal(kFuzz / "crashes" / "scenario" / "planning_cells_overflow.yaml", scenario);
  EXPECT_NE(message.find("too large for the path planner"), std::string::npos) << "got: '" << message << "'";
  EXPECT_EQ(message.find("-9223372036854775808"), std::string::npos) << "got: '" << message << "'";
}

// A robot, place or wall beyond the range of float is refused.
// DISABLED: crashes. Coordinates are checked finite as doubles only (src/scenario/scenario.cpp, read_pose and
// StrictNode::as_vec2), but Box2D keeps floats: robot.start [1e308, 1] is accepted by `groundhog validate`,
// and `groundhog run` aborts in b2Body::b2Body ("bd->position.IsValid()" failed, exit 134) once
// World::Impl converts it with static_cast<float>. With assertions on, the loader already fails in
// Reader::default_grid: lo / cell overflows to infinity, and Grid::Grid asserts origin_.allFinite(). A bound
// on coordinates (a world within, say, 1e6 m of its origin) refuses all of these with a message.
TEST(FuzzFound, DISABLED_RobotBeyondFloatRangeIsRefused) {
  const std::string message =
      refusal(kFuzz / "crashes" / "scenario" / "robot_beyond_float_range.yaml", scenario);
  EXPECT_NE(message.find("robot.start"), std::string::npos) << "got: '" << message << "'";
}

// A map image whose header asks for more pixels than groundhog accepts is refused before anything is
// allocated, in every format, as PGM and PNG are.
// DISABLED: out of memory under the fuzzer (malloc of 3000900072 bytes). decode_map_image
// (src/io/map_server.cpp) reads P5 and P2 itself and checks PNG headers (check_png_size), but passes every
// other format to cv::imdecode, which allocates the whole raster before decode_with_opencv compares it with
// kMaxPixels: a 25-byte plain PPM ("P3", 10003 x 100000 pixels) or a 70-byte BMP (32000 x 32000) makes
// it allocate 3 GB. Where the allocation succeeds (overcommit) the file is then refused as "not an image",
// after OpenCV printed its own errors on stderr; under a memory limit the process can die. Refusing the
// formats map_server does not use, or reading their size first, fixes it.
TEST(FuzzFound, DISABLED_HugeImageHeadersAreRefusedBeforeDecoding) {
  for (const char* file : {"ppm_header_10003x100000.ppm", "bmp_header_32000x32000.bmp"}) {
    SCOPED_TRACE(file);
    const std::string message = refusal(kFuzz / "crashes" / "map_image" / file, fuzz::map_image_entry);
    EXPECT_NE(message.find("map too large"), std::string::npos) << "got: '" << message << "'";
  }
}

}  // namespace
}  // namespace groundhog::reliability
