// Nothing lost: a run killed at any moment leaves every output either as it was or whole and new, and a
// saved memory carries learning on into the next run.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <random>
#include <signal.h>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>

#include <groundhog/core/input_error.h>
#include <groundhog/io/memory_file.h>

#include "groundhog_process.h"

namespace groundhog::reliability {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Experiment 1 over this many weekdays runs for a fraction of a second, and saves its outputs at the end.
constexpr int kKillRunDays = 6;
// Runs killed; every second one is killed at a random moment of the whole run, the others at a random moment
// of its final saves.
constexpr int kKills = 40;

std::vector<std::string> kill_run_args(const fs::path& dir) {
  return {"run",
          scenario_path("experiment1.yaml").string(),
          "--days",
          std::to_string(kKillRunDays),
          "--quiet",
          "--out",
          (dir / "out").string(),
          "--memory-out",
          (dir / "memory_out.txt").string()};
}

// What a file on disk is after a kill.
enum class State { kAbsent, kOld, kNew };

// The file is absent, the old one, or a complete new one that loads; anything else fails the test.
State classify(const fs::path& file, const std::string& old_bytes, const std::string& new_bytes) {
  if (!fs::exists(file)) return State::kAbsent;
  const std::string bytes = slurp(file);
  if (bytes == old_bytes) return State::kOld;
  EXPECT_NO_THROW(io::load_memory(file)) << file << " is neither the old file nor one that loads";
  EXPECT_EQ(bytes, new_bytes) << file << " is neither the old file nor the run's whole new one";
  return State::kNew;
}

// A CSV output is absent (the kill came before it was committed) or whole.
void expect_absent_or_whole(const fs::path& file, const std::string& whole) {
  if (!fs::exists(file)) return;
  EXPECT_EQ(slurp(file), whole) << file << " is there but not whole";
}

// Waits until the run has begun its final saves (the summary's temporary file is in its staging folder, or
// the summary is in its folder), it has ended, or `longest` has passed.
void wait_for_saves(const fs::path& out, pid_t pid, Clock::duration longest) {
  const fs::path staging =
      out.parent_path() / ("." + out.filename().string() + ".staging." + std::to_string(pid));
  const fs::path temporary = staging / ("summary.json.tmp." + std::to_string(pid));
  const fs::path summary = out / "summary.json";
  const Clock::time_point until = Clock::now() + longest;
  while (!fs::exists(temporary) && !fs::exists(summary) && Clock::now() < until && !has_exited(pid))
    std::this_thread::sleep_for(std::chrono::microseconds(50));
}

// SIGKILL at random moments, many times: each time both memory files (the run's memory.txt and
// --memory-out) are absent, the old file, or the whole new one, and the CSV outputs are absent or whole.
TEST(CrashSafety, KilledRunsLeaveOldOrWholeNewFiles) {
  const fs::path base = scratch("reference");
  // The old memory every run starts from: a day's learning with another beta, saved by a complete run.
  Result r = run_groundhog({"run", scenario_path("experiment1.yaml").string(), "--quiet", "--out",
                            (base / "old").string(), "--set", "conditioning.beta.hit_front=0.5"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string old_bytes = slurp(base / "old" / "memory.txt");
  ASSERT_NO_THROW(io::parse_memory(old_bytes, "old"));

  // A complete run gives the new files, and how long a run and its saves take.
  const auto started = Clock::now();
  const pid_t reference = start_groundhog(kill_run_args(base));
  wait_for_saves(base / "out", reference, std::chrono::seconds(600));
  const auto saving = Clock::now();
  ASSERT_EQ(wait_for(reference), 0);
  const auto run_time = Clock::now() - started;
  const auto save_time = std::max<Clock::duration>(Clock::now() - saving, std::chrono::milliseconds(1));
  const std::string new_bytes = slurp(base / "memory_out.txt");
  ASSERT_EQ(slurp(base / "out" / "memory.txt"), new_bytes);
  ASSERT_NE(new_bytes, old_bytes);
  std::vector<std::pair<std::string, std::string>> csvs;
  for (const char* name : {"updates.csv", "events.csv", "errands.csv", "days.csv"})
    csvs.emplace_back(name, slurp(base / "out" / name));

  std::mt19937_64 random(20260101);  // seeded: a failure repeats
  int killed = 0;
  int old_seen = 0;
  int new_seen = 0;
  int mixed = 0;  // one file old, the other new: the kill fell between the two saves
  int leftovers = 0;
  for (int i = 0; i < kKills; ++i) {
    SCOPED_TRACE("kill " + std::to_string(i));
    const fs::path dir = scratch("kill" + std::to_string(i));
    fs::create_directories(dir / "out");
    io::save_memory(io::parse_memory(old_bytes, "old"), dir / "out" / "memory.txt");
    io::save_memory(io::parse_memory(old_bytes, "old"), dir / "memory_out.txt");

    const pid_t pid = start_groundhog(kill_run_args(dir));
    Clock::duration delay;
    if (i % 2 == 0) {
      // Anywhere in the run, and a little after its end.
      std::uniform_int_distribution<std::int64_t> pick(0, (run_time + run_time / 5).count());
      delay = Clock::duration(pick(random));
    } else {
      // In the saves: from the first temporary file of the commit on.
      wait_for_saves(dir / "out", pid, 2 * run_time);
      std::uniform_int_distribution<std::int64_t> pick(0, (save_time + save_time / 2).count());
      delay = Clock::duration(pick(random));
    }
    std::this_thread::sleep_for(delay);
    ::kill(pid, SIGKILL);
    const int status = wait_for(pid);
    ASSERT_TRUE(status == 0 || status == -SIGKILL) << "the run ended with " << status;
    if (status == -SIGKILL) ++killed;

    const State run_memory = classify(dir / "out" / "memory.txt", old_bytes, new_bytes);
    const State memory_out = classify(dir / "memory_out.txt", old_bytes, new_bytes);
    // Files and the folder are only ever replaced, never removed, so both are always there.
    EXPECT_NE(run_memory, State::kAbsent);
    EXPECT_NE(memory_out, State::kAbsent);
    // memory.txt is saved before --memory-out: a new --memory-out with an old memory.txt is impossible.
    EXPECT_FALSE(memory_out == State::kNew && run_memory == State::kOld);
    for (const auto& [name, whole] : csvs) expect_absent_or_whole(dir / "out" / name, whole);
    if (run_memory == State::kOld && memory_out == State::kOld) ++old_seen;
    if (run_memory == State::kNew && memory_out == State::kNew) ++new_seen;
    if (run_memory != memory_out) ++mixed;
    // Temporaries and the staging folder of a killed writer stay behind (nothing can remove them at SIGKILL;
    // the next run does); they must never be mistaken for the files.
    for (const fs::path& folder : {dir, dir / "out"}) {
      for (const auto& entry : fs::directory_iterator(folder))
        leftovers += entry.path().filename().string().find(".tmp.") != std::string::npos ? 1 : 0;
    }
    if (::testing::Test::HasFailure()) break;
  }
  std::cout << kKills << " runs: " << killed << " killed before their end; memories old " << old_seen
            << " times, new " << new_seen << " times, one old and one new " << mixed << " times; "
            << leftovers << " temporary files left behind by killed writers\n";
  // The kills must have landed both before the saves and after them, or the test proved little.
  EXPECT_GT(killed, kKills / 4);
  EXPECT_GT(old_seen, 0);
  EXPECT_GT(new_seen + mixed, 0);
}

// ---------------------------------------------------------------------------------------------------------
// --memory-in and --memory-out continue learning.

std::vector<std::string> experiment1_args(const fs::path& out, std::vector<std::string> extra) {
  std::vector<std::string> args = {"run", scenario_path("experiment1.yaml").string(), "--quiet", "--out",
                                   out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

// With conditioning off, a run continued from a memory saves exactly the memory it was given: nothing is lost
// or rounded on the way through --memory-in and --memory-out.
TEST(CrashSafety, MemoryPassesThroughARunUnchanged) {
  const fs::path dir = scratch("pass_through");
  Result r = run_groundhog(
      experiment1_args(dir / "first", {"--days", "2", "--memory-out", (dir / "first.txt").string()}));
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_groundhog(experiment1_args(dir / "second",
                                     {"--memory-in", (dir / "first.txt").string(), "--memory-out",
                                      (dir / "second.txt").string(), "--set", "conditioning.enabled=false"}));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(first_difference(slurp(dir / "first.txt"), slurp(dir / "second.txt")), "");
}

// Runs a scenario's Monday, then its Tuesday from Monday's memory (day 2 of the calendar, at the same time of
// day), and both days in one run from the same Monday at the same time. The folders: chain/monday,
// chain/tuesday and chain/both.
fs::path run_chained_and_whole(const std::string& scenario) {
  const fs::path dir = scratch("chain");
  const auto args = [&](const char* out, std::vector<std::string> extra) {
    std::vector<std::string> all = {"run", scenario_path(scenario).string(), "--quiet", "--out",
                                    (dir / out).string()};
    all.insert(all.end(), extra.begin(), extra.end());
    return all;
  };
  Result r = run_groundhog(args("monday", {"--days", "1", "--memory-out", (dir / "monday.txt").string()}));
  EXPECT_EQ(r.code, 0) << r.err;
  r = run_groundhog(args("tuesday", {"--days", "1", "--memory-in", (dir / "monday.txt").string(), "--set",
                                     "run.start.weekday=Tue", "--set", "run.start.day=2"}));
  EXPECT_EQ(r.code, 0) << r.err;
  r = run_groundhog(args("both", {"--days", "2"}));
  EXPECT_EQ(r.code, 0) << r.err;
  return dir;
}

// The rows of a CSV output that belong to day 2 ("2,Tue,..."), header left out.
std::string day_two_rows(const fs::path& csv) {
  std::string rows;
  std::istringstream lines(slurp(csv));
  for (std::string line; std::getline(lines, line);) {
    if (line.starts_with("2,")) rows += line + "\n";
  }
  return rows;
}

// Two one-day runs of experiment 1 chained through --memory-out and --memory-in learn what one two-day run
// learns from the same Monday at the same time.
TEST(CrashSafety, ChainedDaysLearnWhatOneLongerRunLearns) {
  const fs::path dir = run_chained_and_whole("experiment1.yaml");
  EXPECT_EQ(first_difference(slurp(dir / "tuesday" / "memory.txt"), slurp(dir / "both" / "memory.txt")), "")
      << "chained (left) against one two-day run (right)";
}

// The chained Tuesday of experiment 1 drives what the two-day run drives on its Tuesday: each day starts
// with the robot on its start pose and the box at its first placement, whatever the day before left.
TEST(CrashSafety, ChainedDaysDriveWhatOneLongerRunDrives) {
  const fs::path dir = run_chained_and_whole("experiment1.yaml");
  for (const char* csv : {"errands.csv", "events.csv", "updates.csv"}) {
    SCOPED_TRACE(csv);
    EXPECT_EQ(first_difference(day_two_rows(dir / "tuesday" / csv), day_two_rows(dir / "both" / csv)), "")
        << "chained (left) against one two-day run (right)";
  }
}

// Chained days of the office week learn what one two-day run learns: there, Tuesday learns.
TEST(CrashSafety, ChainedOfficeDaysLearnWhatOneLongerRunLearns) {
  const fs::path dir = run_chained_and_whole("office_week.yaml");
  EXPECT_EQ(first_difference(slurp(dir / "tuesday" / "memory.txt"), slurp(dir / "both" / "memory.txt")), "")
      << "chained (left) against one two-day run (right)";
}

}  // namespace
}  // namespace groundhog::reliability
