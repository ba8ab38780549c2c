#pragma once

// The groundhog binary as a child process, for the tests that must see what a user sees: exit codes, the
// files on disk, and what a kill at any moment leaves behind.

#include <filesystem>
#include <string>
#include <sys/types.h>
#include <vector>

namespace groundhog::reliability {

/// The scenarios that ship with groundhog, and the test data.
std::filesystem::path scenario_path(const std::string& name);
std::filesystem::path test_data_path(const std::string& relative);

/// A fresh, empty folder of the test's own (CTest runs the cases in parallel), under the test's temporary
/// folder, named after the running test and `name`.
std::filesystem::path scratch(const std::string& name);

/// The whole content of a file; empty if it cannot be read.
std::string slurp(const std::filesystem::path& file);

struct Result {
  int code = -1;  ///< the exit code, or -1 when a signal ended the process
  int signal = 0;
  std::string out;
  std::string err;
};

/// Runs `groundhog ARGS...` to its end, stdin from /dev/null, capturing its output.
Result run_groundhog(const std::vector<std::string>& args);

/// The same with the address space limited to `address_space_mb`, so that a run that would take all the
/// memory fails fast instead of taking the machine down.
Result run_groundhog_limited(const std::vector<std::string>& args, long address_space_mb);

/// The same with every file it writes limited to `file_size_blocks` blocks of the shell's `ulimit -f` (512
/// bytes or 1 KiB), so that a write fails as on a full disk.
Result run_groundhog_file_limited(const std::vector<std::string>& args, long file_size_blocks);

/// Starts `groundhog ARGS...` with its output thrown away; returns the process id.
pid_t start_groundhog(const std::vector<std::string>& args);

/// The same with its standard output and error written to files.
pid_t start_groundhog_logged(const std::vector<std::string>& args, const std::filesystem::path& out,
                             const std::filesystem::path& err);

/// Whether a process started by start_groundhog has ended, without collecting it.
bool has_exited(pid_t pid);

/// Waits for a process started by start_groundhog; the exit code, or -signal when a signal ended it.
int wait_for(pid_t pid);

/// The first line where two texts differ, as "line N: 'a' vs 'b'", or "" when they are the same.
std::string first_difference(const std::string& a, const std::string& b);

}  // namespace groundhog::reliability
