#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <groundhog/core/input_error.h>
#include <groundhog/io/atomic_file.h>
#include <groundhog/io/trajectory_file.h>
#include <groundhog/sim/crowd_config.h>

namespace groundhog::io {
namespace {

using sim::PedestrianTrack;

const std::filesystem::path kDataDir = std::filesystem::path(GROUNDHOG_TEST_DATA_DIR) / "crowds";

std::vector<PedestrianTrack> load_fixture(const std::string& name, const TrajectoryTiming& timing = {}) {
  return parse_trajectories(read_file(kDataDir / name), name, timing);
}

// A tab-separated file with float ids gives one track per pedestrian, sorted by id, samples sorted by time.
TEST(TrajectoryFile, ReadsTracksSortedByIdAndTime) {
  const std::vector<PedestrianTrack> tracks = load_fixture("valid_tabs.txt");
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_EQ(tracks[0].id, 1);
  EXPECT_EQ(tracks[1].id, 2);
  EXPECT_THAT(tracks[1].t, ::testing::ElementsAre(0.0, 0.4, 0.8));
  ASSERT_EQ(tracks[1].p.size(), 3u);
  EXPECT_EQ(tracks[1].p[2], Eigen::Vector2d(5.0, 4.0));
}

// Frames that nobody is in are left out of the file, and time still follows the frame id.
TEST(TrajectoryFile, TimeFollowsTheFrameIdAcrossGaps) {
  const std::vector<PedestrianTrack> tracks = load_fixture("valid_tabs.txt");
  EXPECT_THAT(tracks[0].t, ::testing::ElementsAre(0.0, 0.4, 30.0 / 10.0 * 0.4));
  EXPECT_EQ(tracks[0].p[1], Eigen::Vector2d(1.5, 2.0));
}

// Spaces, runs of spaces, carriage returns, comments, blank lines and integer ids are all read.
TEST(TrajectoryFile, AcceptsSpacesAndIntegerIds) {
  const std::vector<PedestrianTrack> tracks = load_fixture("valid_spaces.txt", {1, 0.1});
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_EQ(tracks[0].id, 3);
  EXPECT_EQ(tracks[1].id, 7);
  EXPECT_THAT(tracks[0].t, ::testing::ElementsAre(0.0, 0.1));
  EXPECT_EQ(tracks[0].p[1], Eigen::Vector2d(1.0, 1.25));
  EXPECT_EQ(tracks[1].p[1], Eigen::Vector2d(0.5, 0.0));
}

// Time 0 is the file's first frame, and the timing sets the step and its length.
TEST(TrajectoryFile, TimeStartsAtTheFirstFrame) {
  const std::vector<PedestrianTrack> tracks =
      parse_trajectories("50 1 0 0\n60 1 1 0\n90 1 2 0\n", "t", {5, 0.5});
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_THAT(tracks[0].t, ::testing::ElementsAre(0.0, 1.0, 4.0));
}

// Each invalid fixture is refused with its own message, naming the line.
TEST(TrajectoryFile, RefusesEachInvalidFileWithItsMessage) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"invalid_columns.txt", "invalid_columns.txt:3: expected 4 columns 'frame pedestrian x y', found 3"},
      {"invalid_not_a_number.txt", "invalid_not_a_number.txt:2: x is not a number: 'abc'"},
      {"invalid_nan.txt", "invalid_nan.txt:3: y must be finite, not nan"},
      {"invalid_infinite_frame.txt", "invalid_infinite_frame.txt:2: frame id must be finite, not inf"},
      {"invalid_fractional_frame.txt",
       "invalid_fractional_frame.txt:2: frame id must be a whole number, not 10.5"},
      {"invalid_fractional_pedestrian.txt",
       "invalid_fractional_pedestrian.txt:2: pedestrian id must be a whole number, not 1.25"},
      {"invalid_pedestrian_range.txt",
       "invalid_pedestrian_range.txt:2: pedestrian id is out of range: 3000000000"},
      {"invalid_duplicate.txt", "invalid_duplicate.txt:5: pedestrian 1 appears twice in frame 10"},
      {"invalid_empty.txt", "invalid_empty.txt: no trajectory rows"},
  };
  for (const auto& [name, expected] : cases) {
    SCOPED_TRACE(name);
    try {
      load_fixture(name);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), expected);
    }
  }
  // Every invalid fixture in the folder is in the table above.
  std::set<std::string> listed;
  for (const auto& entry : cases) listed.insert(entry.first);
  for (const auto& entry : std::filesystem::directory_iterator(kDataDir)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with("invalid_")) {
      EXPECT_TRUE(listed.contains(name)) << name << " is not checked";
    }
  }
}

// Loading a file that does not exist is an input error that names the file.
TEST(TrajectoryFile, MissingFileIsAnInputError) {
  try {
    load_trajectories("no/such/crowd.txt");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::StartsWith("no/such/crowd.txt: cannot open"));
  }
}

// The zara01 asset loads whole: 148 pedestrians, 5153 samples, about 360 s of recording.
TEST(TrajectoryFile, LoadsTheZara01Asset) {
  const std::vector<PedestrianTrack> tracks =
      load_trajectories(std::filesystem::path(GROUNDHOG_SOURCE_DIR) / "assets/crowds/crowds_zara01.txt");
  EXPECT_EQ(tracks.size(), 148u);
  std::size_t samples = 0;
  for (const PedestrianTrack& track : tracks) samples += track.t.size();
  EXPECT_EQ(samples, 5153u);
  sim::CrowdReplayConfig config;
  config.tracks = tracks;
  ASSERT_FALSE(sim::find_problem(config)) << sim::find_problem(config).message();
  // Last frame 9010 at 0.4 s a step of 10, plus one sample period.
  EXPECT_NEAR(sim::recording_duration(tracks), 360.8, 1e-9);
}

}  // namespace
}  // namespace groundhog::io
