// Bad input refused through the binary, as a user meets it: exit code 2, the file's own message, and
// nothing written.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "groundhog_process.h"
#include "support/expected_error.h"

namespace groundhog::reliability {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// The files of a folder with an extension, in name order.
std::vector<fs::path> files_in(const fs::path& folder, const std::string& extension) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.is_regular_file() && entry.path().extension() == extension) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string first_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}

// The message a file of tests/data/invalid names on its first line, with $FILE replaced by its path.
std::string expected_message(const fs::path& scenario) {
  const std::optional<std::string> message = groundhog::testing::expected_error(scenario);
  EXPECT_TRUE(message) << scenario << " must name its expected error";
  return message.value_or("");
}

// A scenario that should be refused but is not could ask for all the memory there is (a huge grid, a map
// read from /dev/zero): the runs have a limit, so that such a regression fails the test, not the machine.
constexpr long kMemoryLimitMb = 4096;

// Every invalid scenario: `groundhog run` exits 2 with the file's message and creates neither the output
// folder nor the --memory-out file.
TEST(BadInput, InvalidScenariosExitTwoAndWriteNothing) {
  const std::vector<fs::path> scenarios = files_in(test_data_path("invalid"), ".yaml");
  ASSERT_GE(scenarios.size(), 30u);
  for (const fs::path& scenario : scenarios) {
    SCOPED_TRACE(scenario.filename().string());
    const fs::path dir = scratch("run");
    const std::string message = "groundhog: error: " + expected_message(scenario) + "\n";
    const Result r = run_groundhog_limited({"run", scenario.string(), "--out", (dir / "out").string(),
                                            "--memory-out", (dir / "memory.txt").string()},
                                           kMemoryLimitMb);
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err, message);
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(fs::exists(dir / "out"));
    EXPECT_FALSE(fs::exists(dir / "memory.txt"));
  }
}

// A valid memory of experiment 1, and the corrupt, truncated and foreign files made from it and found in
// tests/data.
struct BadMemory {
  std::string name;
  fs::path file;
  std::string message;  ///< part of what stderr must say
};

std::vector<BadMemory> bad_memories(const fs::path& dir) {
  std::vector<BadMemory> bad;
  // The catalogue of corrupt memory files.
  for (const fs::path& file : files_in(test_data_path("memory_invalid"), ".txt")) {
    const std::string line = first_line(file);
    // "# error: memory:LINE: what" names the file "memory"; through the binary it is the path.
    const std::string what = line.substr(line.find(':', std::string("# error: ").size()));
    bad.push_back({file.filename().string(), file, file.string() + what});
  }
  // Truncated copies of a real memory, cut anywhere before its end line is whole.
  const Result r = run_groundhog({"run", scenario_path("experiment1.yaml").string(), "--quiet", "--days", "2",
                                  "--out", (dir / "valid").string()});
  EXPECT_EQ(r.code, 0) << r.err;
  const std::string valid = slurp(dir / "valid" / "memory.txt");
  const std::size_t end = valid.rfind("end ");
  EXPECT_NE(end, std::string::npos);
  for (const std::size_t length : {std::size_t{0}, std::size_t{1}, std::size_t{40}, std::size_t{90},
                                   valid.find("grid") + 9, valid.find("keying") + 3, end - 1, end, end + 3}) {
    const fs::path file = dir / ("truncated_" + std::to_string(length) + ".txt");
    std::ofstream(file, std::ios::binary) << valid.substr(0, length);
    bad.push_back({"truncated at byte " + std::to_string(length), file, file.string() + ":"});
  }
  // Foreign files: a picture, a scenario, bytes of no format at all.
  bad.push_back({"a PNG", test_data_path("maps/grey.png"), "not a groundhog memory file"});
  bad.push_back({"a scenario", scenario_path("experiment1.yaml"), "not a groundhog memory file"});
  std::string noise;
  for (int i = 0; i < 4096; ++i) noise += static_cast<char>((i * 7919 + 13) % 256);
  std::ofstream(dir / "noise.bin", std::ios::binary) << noise;
  bad.push_back({"noise", dir / "noise.bin", (dir / "noise.bin").string() + ":"});
  // A sound memory of another world: the corridor's grid.
  const Result corridor = run_groundhog({"run", scenario_path("corridor.yaml").string(), "--quiet", "--days",
                                         "1", "--out", (dir / "corridor").string()});
  EXPECT_EQ(corridor.code, 0) << corridor.err;
  bad.push_back({"another scenario's memory", dir / "corridor" / "memory.txt", "grid"});
  // A folder, and a file that is not there.
  bad.push_back({"a folder", dir, "is a directory"});
  bad.push_back({"a missing file", dir / "no_such_memory.txt", "cannot open"});
  return bad;
}

// A corrupt, truncated or foreign memory given to --memory-in: exit 2, the problem named, nothing written.
TEST(BadInput, BadMemoryInExitsTwoAndWritesNothing) {
  const fs::path dir = scratch("memories");
  for (const BadMemory& memory : bad_memories(dir)) {
    SCOPED_TRACE(memory.name);
    const fs::path out = scratch("run");
    const Result r =
        run_groundhog({"run", scenario_path("experiment1.yaml").string(), "--memory-in", memory.file.string(),
                       "--out", (out / "out").string(), "--memory-out", (out / "memory.txt").string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_THAT(r.err, HasSubstr(memory.message));
    EXPECT_FALSE(fs::exists(out / "out"));
    EXPECT_FALSE(fs::exists(out / "memory.txt"));
  }
}

// The same memories given to `groundhog render`: exit 2, the problem named, the output folder not created.
TEST(BadInput, BadMemoryToRenderExitsTwoAndWritesNothing) {
  const fs::path dir = scratch("memories");
  for (const BadMemory& memory : bad_memories(dir)) {
    SCOPED_TRACE(memory.name);
    const fs::path out = scratch("render");
    const Result r =
        run_groundhog({"render", memory.file.string(), "--scenario",
                       scenario_path("experiment1.yaml").string(), "--out", (out / "pictures").string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_THAT(r.err, HasSubstr(memory.message));
    EXPECT_FALSE(fs::exists(out / "pictures"));
  }
}

// ---------------------------------------------------------------------------------------------------------
// Destinations and options checked before the run: exit 2, the option named, nothing written.

std::vector<std::string> experiment1_run(const fs::path& out, std::vector<std::string> extra) {
  std::vector<std::string> args = {"run", scenario_path("experiment1.yaml").string(), "--quiet", "--out",
                                   out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

// --memory-out naming a folder.
TEST(BadInput, MemoryOutThatIsAFolderIsRefusedBeforeTheRun) {
  const fs::path dir = scratch("memory_out_folder");
  fs::create_directory(dir / "memory.txt");
  const Result r =
      run_groundhog(experiment1_run(dir / "out", {"--memory-out", (dir / "memory.txt").string()}));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "groundhog: error: --memory-out " + (dir / "memory.txt").string() +
                       ": is a folder, not a file\n");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// --memory-out in a place where no file can be created (/proc takes none, whoever asks).
TEST(BadInput, MemoryOutInAReadOnlyPlaceIsRefusedBeforeTheRun) {
  const fs::path dir = scratch("memory_out_read_only");
  const Result r =
      run_groundhog(experiment1_run(dir / "out", {"--memory-out", "/proc/groundhog_memory.txt"}));
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(
      r.err, HasSubstr("groundhog: error: --memory-out /proc/groundhog_memory.txt: cannot write in /proc: "));
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// --out in a place where no folder can be made.
TEST(BadInput, OutInAReadOnlyPlaceIsRefused) {
  const Result r = run_groundhog(experiment1_run("/proc/groundhog_out", {}));
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("groundhog: error: --out /proc/groundhog_out: cannot write in /proc: "));
  EXPECT_FALSE(fs::exists("/proc/groundhog_out"));
}

// --out naming a file: the file is left alone.
TEST(BadInput, OutThatIsAFileIsRefused) {
  const fs::path dir = scratch("out_file");
  std::ofstream(dir / "notes.txt") << "mine";
  const Result r = run_groundhog(experiment1_run(dir / "notes.txt", {}));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "groundhog: error: --out " + (dir / "notes.txt").string() + ": is a file, not a folder\n");
  EXPECT_EQ(slurp(dir / "notes.txt"), "mine");
}

// --out under a file.
TEST(BadInput, OutUnderAFileIsRefused) {
  const fs::path dir = scratch("out_under_file");
  std::ofstream(dir / "notes.txt") << "mine";
  const Result r = run_groundhog(experiment1_run(dir / "notes.txt" / "out", {}));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "groundhog: error: --out " + (dir / "notes.txt" / "out").string() + ": " +
                       (dir / "notes.txt").string() + " is a file, not a folder\n");
  EXPECT_EQ(slurp(dir / "notes.txt"), "mine");
}

// A negative --seed is refused, not wrapped round to a huge one; so is one beyond a scenario's own seed,
// whose limit --seed shares.
TEST(BadInput, SeedOutsideAScenariosSeedIsRefused) {
  const fs::path dir = scratch("seed");
  for (const char* seed : {"-1", "9223372036854775808", "18446744073709551615"}) {
    const Result r = run_groundhog(experiment1_run(dir / "out", {"--seed", seed}));
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err, "groundhog: error: --seed " + std::string(seed) +
                         ": must be a whole number from 0 to 9223372036854775807\n");
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// A command that is none is named, with the commands there are.
TEST(BadInput, UnknownCommandIsNamed) {
  const Result r = run_groundhog({"runn", scenario_path("experiment1.yaml").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "groundhog: error: no command 'runn'; the commands are run, render, compare, sweep, aggregate, "
            "export, trace, validate (groundhog --help)\n");
}

// A number option given what is no number, or one out of its range, says what it must be.
TEST(BadInput, BadNumberOptionSaysWhatItMustBe) {
  const fs::path dir = scratch("bad_days");
  for (const char* days : {"abc", "0", "1.5"}) {
    const Result r = run_groundhog(experiment1_run(dir / "out", {"--days", days}));
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err, "groundhog: error: --days: must be a whole number from 1 to 100000, not '" +
                         std::string(days) + "' (groundhog run --help)\n");
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// A --baseline whose day number no run can reach is refused at once, with its file and line.
TEST(BadInput, BaselineDayBeyondAnyRunIsRefused) {
  const fs::path dir = scratch("baseline");
  const Result good = run_groundhog(experiment1_run(dir / "base", {}));
  ASSERT_EQ(good.code, 0) << good.err;
  std::string days = slurp(dir / "base" / "days.csv");
  days.replace(days.find("\n1,") + 1, 1, "1000000000");
  std::ofstream(dir / "days.csv") << days;
  const Result r = run_groundhog(experiment1_run(dir / "out", {"--baseline", (dir / "days.csv").string()}));
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("groundhog: error: " + (dir / "days.csv").string() + ":2: day "));
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// A --memory-in whose grid differs from the scenario's only in its origin, by less than a micrometre: the
// message says it is the origin, with numbers that differ.
TEST(BadInput, MemoryInGridMismatchNamesWhatDiffers) {
  const fs::path dir = scratch("grid_mismatch");
  Result r = run_groundhog(experiment1_run(dir / "first", {"--memory-out", (dir / "memory.txt").string()}));
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_groundhog(experiment1_run(dir / "out", {"--memory-in", (dir / "memory.txt").string(), "--set",
                                                  "conditioning.grid.origin=[0.0000001, 0.0]"}));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "groundhog: error: " + (dir / "memory.txt").string() +
                       ": the memory's grid has its origin at (0, 0), the scenario's at (1e-07, 0)\n");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// A memory of the thesis's rule given to a run of another model: exit 2, the file and line named, nothing
// written.
TEST(BadInput, MemoryOfAnotherModelIsRefused) {
  const fs::path dir = scratch("other_model");
  Result r = run_groundhog(experiment1_run(dir / "first", {"--memory-out", (dir / "memory.txt").string()}));
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_groundhog(experiment1_run(
      dir / "out", {"--memory-in", (dir / "memory.txt").string(), "--set", "learning.model=oracle"}));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "groundhog: error: " + (dir / "memory.txt").string() +
                ":2: a memory of model rescorla_wagner, but the scenario's learning.model is oracle\n");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace groundhog::reliability
