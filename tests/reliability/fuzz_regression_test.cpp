// The fuzz targets' seed corpora and the inputs the fuzzers found, replayed in every build: each loads or
// is refused with an InputError, and nothing else escapes.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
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
void override_lines(const std::string& bytes) { fuzz::override_entry(bytes, kAnchor); }

// The seed corpora.
TEST(FuzzCorpus, ScenarioSeedsLoadOrAreRefused) { replay_corpus("scenario", scenario); }
TEST(FuzzCorpus, OverrideSeedsLoadOrAreRefused) { replay_corpus("override", override_lines); }
TEST(FuzzCorpus, MemorySeedsLoadOrAreRefused) { replay_corpus("memory", fuzz::memory_entry); }
TEST(FuzzCorpus, MapImageSeedsLoadOrAreRefused) { replay_corpus("map_image", fuzz::map_image_entry); }
TEST(FuzzCorpus, TrajectorySeedsLoadOrAreRefused) { replay_corpus("trajectory", fuzz::trajectory_entry); }

// ---------------------------------------------------------------------------------------------------------
// What the fuzzers and the probes around them found: tests/fuzz/crashes/<target>/, each kept once fixed.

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

// A grid of cells too large for a double to count the planner's cells is refused with a sound message.
// (Found by the fuzzer: an infinite count was cast to an integer for the message; now the cell size is
// refused first.)
TEST(FuzzFound, PlanningCellCountIsSound) {
  const std::string message =
      refusal(kFuzz / "crashes" / "scenario" / "planning_cells_overflow.yaml", scenario);
  EXPECT_NE(message.find("conditioning.grid.cell_size"), std::string::npos) << "got: '" << message << "'";
  EXPECT_EQ(message.find("-9223372036854775808"), std::string::npos) << "got: '" << message << "'";
}

// A file name longer than the system allows is refused at its key, not thrown as a filesystem error.
// (Found by the fuzzer: std::filesystem::exists threw on it.)
TEST(FuzzFound, OverlongFileNameIsRefused) {
  const std::string message = refusal(kFuzz / "crashes" / "scenario" / "map_name_too_long.yaml", scenario);
  EXPECT_NE(message.find("world.map"), std::string::npos) << "got: '" << message << "'";
  EXPECT_NE(message.find("cannot read"), std::string::npos) << "got: '" << message << "'";
}

// Runs the entry on the file in a child process (gtest's death-test machinery), so that an input that still
// crashes fails this test instead of ending the whole test program. The child succeeds when the input is
// refused with a message that holds `expected`, and prints the message it got.
void expect_refused_in_child(const fs::path& file, const Entry& entry, const std::string& expected) {
  EXPECT_EXIT(
      {
        const std::string message = refusal(file, entry);
        std::fprintf(stderr, "refused with: '%s'\n", message.c_str());
        std::_Exit(message.find(expected) != std::string::npos ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "")
      << file.filename();
}

// A robot beyond the range of float is refused with a message that names it. (Found by the fuzzer: Box2D
// aborted on the infinite float position, and at 1e308 the default grid's origin overflowed.)
TEST(FuzzFound, RobotBeyondFloatRangeIsRefused) {
  for (const char* file : {"robot_beyond_float_range.yaml", "robot_at_1e308.yaml"})
    expect_refused_in_child(kFuzz / "crashes" / "scenario" / file, scenario, "robot.start");
}

// Images in formats other than PGM and PNG are refused before any decoder sees them. (Found by the fuzzer:
// OpenCV's decoders allocated what a 25-byte PPM or a 70-byte BMP header claimed, 3 GB, before any check.)
TEST(FuzzFound, HugeImageHeadersInOtherFormatsAreRefusedUndecoded) {
  for (const char* file : {"ppm_header_10003x100000.ppm", "bmp_header_32000x32000.bmp"}) {
    expect_refused_in_child(kFuzz / "crashes" / "map_image" / file, fuzz::map_image_entry, "not an image");
  }
}

// Bytes that OpenCV takes for a DICOM picture ("DICM" at offset 128) are refused as not a map. (Found by the
// fuzzer: GDCM failed an assertion and aborted the process.)
TEST(FuzzFound, DicomLookalikeIsRefused) {
  expect_refused_in_child(kFuzz / "crashes" / "map_image" / "dicom_magic_gdcm_assert.bin",
                          fuzz::map_image_entry, "not an image");
}

}  // namespace
}  // namespace groundhog::reliability
