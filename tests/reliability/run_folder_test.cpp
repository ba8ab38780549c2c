// A run's folder is all or nothing: a reader sees the previous run or the whole new one, one run writes it at
// a time, no temporary outlives a signal, and the summary says what the files hold.
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <groundhog/io/memory_file.h>

#include "groundhog_process.h"
#include "support/report_data.h"

namespace groundhog::reliability {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using ::testing::HasSubstr;

std::vector<std::string> experiment1(const fs::path& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"run", scenario_path("experiment1.yaml").string(), "--quiet", "--out",
                                   out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

// Every file under a folder, by its path relative to it, with its bytes.
std::map<std::string, std::string> snapshot(const fs::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    const std::string name = fs::relative(entry.path(), folder).string();
    files[name] = entry.is_regular_file() ? slurp(entry.path()) : "<folder>";
  }
  return files;
}

// The names under a folder that are a writer's temporary or a staging folder.
std::vector<std::string> leftovers(const fs::path& folder) {
  std::vector<std::string> found;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name.find(".tmp.") != std::string::npos || name.find(".staging.") != std::string::npos ||
        name.find(".old.") != std::string::npos)
      found.push_back(fs::relative(entry.path(), folder).string());
  }
  return found;
}

// Waits until `found` says yes, the process has ended, or `longest` has passed.
template <typename Found>
void wait_until(pid_t pid, Clock::duration longest, Found found) {
  const Clock::time_point until = Clock::now() + longest;
  while (!found() && Clock::now() < until && !has_exited(pid))
    std::this_thread::sleep_for(std::chrono::microseconds(50));
}

// Whether a file of this name is anywhere under the folder.
bool exists_under(const fs::path& folder, const std::string& name) {
  std::error_code error;
  for (auto it = fs::recursive_directory_iterator(folder, error); !error && it != fs::end(it);
       it.increment(error)) {
    if (it->path().filename() == name) return true;
  }
  return false;
}

std::size_t rows(const fs::path& csv) {
  std::istringstream lines(slurp(csv));
  std::size_t n = 0;
  for (std::string line; std::getline(lines, line);) ++n;
  return n == 0 ? 0 : n - 1;  // the header
}

// A write that fails (here the file-size limit, as a full disk would) leaves the previous run's folder as it
// was, and nothing beside it.
TEST(RunFolder, FailedWriteLeavesThePreviousRunAsItWas) {
  const fs::path dir = scratch("failed_write");
  Result r = run_groundhog(experiment1(dir / "out"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto before = snapshot(dir / "out");
  r = run_groundhog_file_limited(experiment1(dir / "out", {"--days", "3"}), 16);
  EXPECT_EQ(r.code, 1) << "signal " << r.signal << ": " << r.err;
  EXPECT_THAT(r.err, HasSubstr("cannot write"));
  EXPECT_EQ(snapshot(dir / "out"), before);
  EXPECT_THAT(leftovers(dir), ::testing::IsEmpty());
}

// A folder holding what no run writes (here a folder named updates.csv) is refused before the run: exit 2,
// the entry named, the folder left as it was.
TEST(RunFolder, FolderWithForeignEntriesIsRefused) {
  const fs::path dir = scratch("foreign");
  Result r = run_groundhog(experiment1(dir / "out"));
  ASSERT_EQ(r.code, 0) << r.err;
  fs::remove(dir / "out" / "updates.csv");
  fs::create_directory(dir / "out" / "updates.csv");
  const auto before = snapshot(dir / "out");
  r = run_groundhog(experiment1(dir / "out", {"--days", "2"}));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "groundhog: error: --out " + (dir / "out").string() +
                ": holds updates.csv, which no run writes; give a new folder, an empty one or a previous "
                "run's\n");
  EXPECT_EQ(snapshot(dir / "out"), before);
}

// An --out whose name is longer than a file name may be is bad input: exit 2, the option named.
TEST(RunFolder, OverlongFolderNameIsRefused) {
  const fs::path out = scratch("overlong") / std::string(300, 'b');
  const Result r = run_groundhog(experiment1(out));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("--out " + out.string() + ": File name too long"));
}

// A run into a previous run's folder replaces it whole: no picture of the previous run stays among the new.
TEST(RunFolder, RunReplacesThePreviousRunWhole) {
  const fs::path dir = scratch("replace");
  Result r = run_groundhog(experiment1(dir / "fresh"));
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_groundhog(experiment1(dir / "out", {"--days", "2"}));
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_groundhog(experiment1(dir / "out"));
  ASSERT_EQ(r.code, 0) << r.err;
  auto fresh = snapshot(dir / "fresh");
  auto replaced = snapshot(dir / "out");
  // Only the times differ.
  fresh.erase("summary.json");
  replaced.erase("summary.json");
  fresh.erase("resolved_scenario.yaml");
  replaced.erase("resolved_scenario.yaml");
  std::vector<std::string> fresh_names;
  std::vector<std::string> replaced_names;
  for (const auto& [name, bytes] : fresh) fresh_names.push_back(name);
  for (const auto& [name, bytes] : replaced) replaced_names.push_back(name);
  EXPECT_EQ(replaced_names, fresh_names);
  EXPECT_TRUE(replaced == fresh);
}

// SIGINT in the final saves: the run ends by itself (exit 1) with its folder whole and no temporary left.
TEST(RunFolder, SignalWhileSavingLeavesNoTemporaries) {
  const fs::path dir = scratch("signal_saving");
  const pid_t pid = start_groundhog(
      experiment1(dir / "out", {"--days", "6", "--memory-out", (dir / "memory_out.txt").string()}));
  const std::string temporary = "summary.json.tmp." + std::to_string(pid);
  wait_until(pid, std::chrono::seconds(60), [&] { return exists_under(dir, temporary); });
  ::kill(pid, SIGINT);
  const int status = wait_for(pid);
  EXPECT_TRUE(status == 1 || status == 0) << "ended by signal " << -status;
  EXPECT_THAT(leftovers(dir), ::testing::IsEmpty());
  EXPECT_NO_THROW(io::load_memory(dir / "out" / "memory.txt"));
  EXPECT_NO_THROW(io::load_memory(dir / "memory_out.txt"));
  EXPECT_TRUE(nlohmann::json::accept(slurp(dir / "out" / "summary.json")));
}

// A process id that is no more: a child that has ended and been collected.
pid_t dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return child;
}

// What a killed run leaves (its staging folder, temporaries in the folder and beside --memory-out) is removed
// by the next run into the same places; what a live process owns is not.
TEST(RunFolder, NextRunRemovesWhatAKilledRunLeft) {
  const fs::path dir = scratch("stale");
  Result r = run_groundhog(experiment1(dir / "out"));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string dead = std::to_string(dead_pid());
  const std::string live = std::to_string(::getpid());
  fs::create_directories(dir / (".out.staging." + dead) / "vmaps");
  std::ofstream(dir / (".out.staging." + dead) / "summary.json") << "{}";
  std::ofstream(dir / "out" / ("memory.txt.tmp." + dead)) << "half";
  std::ofstream(dir / ("memory_out.txt.tmp." + dead)) << "half";
  std::ofstream(dir / ("memory_out.txt.tmp." + live)) << "another's";
  r = run_groundhog(experiment1(dir / "out", {"--memory-out", (dir / "memory_out.txt").string()}));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(leftovers(dir), ::testing::ElementsAre("memory_out.txt.tmp." + live));
}

// After an interrupt, summary.json's totals and the terminal's line count the errands and updates that the
// files hold, the day cut short included.
TEST(RunFolder, InterruptedSummaryCountsWhatWasWritten) {
  const fs::path dir = scratch("interrupted");
  const fs::path out = dir / "stdout.txt";
  // The office week's first day takes about a second, with forty errands.
  const pid_t pid = start_groundhog_logged(
      {"run", scenario_path("office_week.yaml").string(), "--days", "2", "--out", (dir / "out").string()},
      out, dir / "stderr.txt");
  wait_until(pid, std::chrono::seconds(60),
             [&] { return fs::exists(dir / ".out.lock") || fs::exists(dir / "out"); });
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ::kill(pid, SIGINT);
  ASSERT_EQ(wait_for(pid), 1);
  const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "out" / "summary.json"));
  ASSERT_TRUE(summary["interrupted"].get<bool>());
  const std::size_t errands = rows(dir / "out" / "errands.csv");
  ASSERT_GT(errands, 0u) << "the interrupt came before the first errand ended: the test proved little";
  EXPECT_EQ(summary["totals"]["errands"].get<std::size_t>(), errands);
  EXPECT_EQ(summary["totals"]["updates"].get<std::size_t>(), rows(dir / "out" / "updates.csv"));
  EXPECT_THAT(slurp(out), HasSubstr("/" + std::to_string(errands) + " errands done"));
}

// After an interrupt, report.html steps through the day cut short too: its events and updates are the page's.
TEST(RunFolder, InterruptedReportShowsTheDayCutShort) {
  const fs::path dir = scratch("interrupted_report");
  const pid_t pid = start_groundhog_logged({"run", scenario_path("office_week.yaml").string(), "--days", "2",
                                            "--quiet", "--out", (dir / "out").string()},
                                           dir / "stdout.txt", dir / "stderr.txt");
  wait_until(pid, std::chrono::seconds(60),
             [&] { return fs::exists(dir / ".out.lock") || fs::exists(dir / "out"); });
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ::kill(pid, SIGINT);
  ASSERT_EQ(wait_for(pid), 1);
  ASSERT_GT(rows(dir / "out" / "errands.csv"), 0u) << "the interrupt came before the first errand ended";
  const nlohmann::json data = groundhog::testing::report_data(slurp(dir / "out" / "report.html"));
  const std::size_t complete = rows(dir / "out" / "days.csv");
  ASSERT_EQ(data["days"].size(), complete + 1);
  EXPECT_TRUE(data["days"].back().value("cut_short", false));
  EXPECT_EQ(data["days"].back()["day"].get<std::size_t>(), complete + 1);
}

// A second run into a folder that a run is writing is refused at once: exit 2, the holder's process named.
TEST(RunFolder, SecondRunIntoALockedFolderIsRefused) {
  const fs::path dir = scratch("locked");
  const pid_t first = start_groundhog(experiment1(dir / "out", {"--days", "5000"}));
  wait_until(first, std::chrono::seconds(5), [&] { return fs::exists(dir / ".out.lock"); });
  const Result second = run_groundhog(experiment1(dir / "out"));
  ::kill(first, SIGKILL);
  wait_for(first);
  EXPECT_EQ(second.code, 2);
  EXPECT_EQ(second.err, "groundhog: error: --out " + (dir / "out").string() + ": another run (process " +
                            std::to_string(first) +
                            ") is writing there; wait for it to end, or give another "
                            "folder\n");
}

// A scenario whose path is not UTF-8 runs to its end, and summary.json is valid JSON with the bad byte
// replaced by U+FFFD.
TEST(RunFolder, NonUtf8ScenarioPathIsWrittenSafely) {
  const fs::path dir = scratch("non_utf8");
  const fs::path scenario = dir / "experiment\xff.yaml";
  fs::copy_file(scenario_path("experiment1.yaml"), scenario);
  const Result r = run_groundhog({"run", scenario.string(), "--quiet", "--out", (dir / "out").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "out" / "summary.json"));
  EXPECT_THAT(summary["scenario_file"].get<std::string>(), HasSubstr("experiment\xEF\xBF\xBD.yaml"));
}

}  // namespace
}  // namespace groundhog::reliability
