#include "groundhog_process.h"

#include <cerrno>
#include <fcntl.h>
#include <fstream>
#include <functional>
#include <signal.h>
#include <spawn.h>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

extern char** environ;

namespace groundhog::reliability {
namespace {

namespace fs = std::filesystem;

std::string test_name() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return info == nullptr ? "no_test" : std::string(info->test_suite_name()) + "_" + info->name();
}

std::vector<char*> argv_of(std::vector<std::string>& words) {
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  return argv;
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

// The shell command that limits the memory of the program it then runs. AddressSanitizer reserves terabytes
// of address space for its shadow, so under it the limit is its own largest allocation instead.
std::string limit_command(long limit_mb) {
  const std::string mb = std::to_string(limit_mb);
  if (kAddressSanitizer) {
    return "export ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}max_allocation_size_mb=" + mb +
           ":allocator_may_return_null=1\" && exec \"$0\" \"$@\"";
  }
  return "ulimit -v " + std::to_string(limit_mb * 1024) + " && exec \"$0\" \"$@\"";
}

// A limit set in the child through a small shell.
struct Limit {
  long memory_mb = 0;    ///< none when 0
  long file_blocks = 0;  ///< none when 0
};

// Spawns the binary with stdin from /dev/null and stdout and stderr to the given files ("" for /dev/null).
pid_t spawn(const std::vector<std::string>& args, const fs::path& out, const fs::path& err, Limit limit) {
  std::vector<std::string> words;
  if (limit.memory_mb > 0) {
    words = {"/bin/sh", "-c", limit_command(limit.memory_mb), GROUNDHOG_BINARY};
  } else if (limit.file_blocks > 0) {
    words = {"/bin/sh", "-c", "ulimit -f " + std::to_string(limit.file_blocks) + " && exec \"$0\" \"$@\"",
             GROUNDHOG_BINARY};
  } else {
    words = {GROUNDHOG_BINARY};
  }
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv = argv_of(words);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  const std::string out_name = out.empty() ? "/dev/null" : out.string();
  const std::string err_name = err.empty() ? "/dev/null" : err.string();
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_name.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_name.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) throw std::runtime_error("cannot start " + words[0]);
  return pid;
}

// The test's own name for what it leaves in the temporary folder, with its build tree's, so that the suites
// of two trees running at once do not share files (a rerun in the same tree replaces them).
std::string scratch_prefix() {
  const std::size_t tree = std::hash<std::string_view>{}(GROUNDHOG_BINARY);
  return "groundhog_reliability_" + test_name() + "_" + std::to_string(tree % 1'000'000'007);
}

Result run(const std::vector<std::string>& args, Limit limit) {
  const fs::path dir = fs::path(::testing::TempDir());
  const fs::path out = dir / (scratch_prefix() + ".out");
  const fs::path err = dir / (scratch_prefix() + ".err");
  const int status = wait_for(spawn(args, out, err, limit));
  Result r;
  r.code = status >= 0 ? status : -1;
  r.signal = status < 0 ? -status : 0;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace

fs::path scenario_path(const std::string& name) {
  return fs::path(GROUNDHOG_SOURCE_DIR) / "scenarios" / name;
}

fs::path test_data_path(const std::string& relative) { return fs::path(GROUNDHOG_TEST_DATA_DIR) / relative; }

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / scratch_prefix() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Result run_groundhog(const std::vector<std::string>& args) { return run(args, {}); }

Result run_groundhog_limited(const std::vector<std::string>& args, long address_space_mb) {
  return run(args, {.memory_mb = address_space_mb});
}

Result run_groundhog_file_limited(const std::vector<std::string>& args, long file_size_blocks) {
  return run(args, {.file_blocks = file_size_blocks});
}

pid_t start_groundhog(const std::vector<std::string>& args) { return spawn(args, {}, {}, {}); }

pid_t start_groundhog_logged(const std::vector<std::string>& args, const fs::path& out, const fs::path& err) {
  return spawn(args, out, err, {});
}

bool has_exited(pid_t pid) {
  siginfo_t info{};
  if (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) != 0) return true;
  return info.si_pid == pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error("waitpid failed");
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return WIFSIGNALED(status) ? -WTERMSIG(status) : -1;
}

std::string first_difference(const std::string& a, const std::string& b) {
  if (a == b) return {};
  std::istringstream sa(a);
  std::istringstream sb(b);
  std::string la;
  std::string lb;
  for (int line = 1;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(sa, la));
    const bool more_b = static_cast<bool>(std::getline(sb, lb));
    if (!more_a && !more_b) return "the texts differ only in their line ends";
    if (!more_a) la = "<end of text>";
    if (!more_b) lb = "<end of text>";
    if (la != lb || !more_a || !more_b)
      return "line " + std::to_string(line) + ": '" + la + "' vs '" + lb + "'";
  }
}

}  // namespace groundhog::reliability
