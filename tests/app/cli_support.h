#pragma once

// Runs the groundhog binary as a user would, each test with files of its own.
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <sys/wait.h>
#include <system_error>
#include <vector>

#include <gtest/gtest.h>

#include "support/output_files.h"

namespace groundhog::testing {

struct Result {
  int code = -1;
  std::string out;
  std::string err;
};

// Names of the files a test makes in the temporary folder: its own, and its build tree's, so that the
// suites of two trees running at once do not share them.
inline std::string scratch_name(const std::string& name) {
  const std::size_t tree = std::hash<std::string_view>{}(GROUNDHOG_BINARY);
  return "groundhog_cli_" + name + "_" + std::to_string(tree % 1'000'000'007);
}

// The files and folders the running test made, removed unless it failed; a failed test's stay, to be read.
// Registered with gtest before the first is recorded.
inline std::vector<std::filesystem::path>& scratch_made();

class ScratchRemover : public ::testing::EmptyTestEventListener {
  void OnTestEnd(const ::testing::TestInfo& info) override {
    if (!info.result()->Failed()) {
      std::error_code ignored;
      for (const std::filesystem::path& path : scratch_made()) std::filesystem::remove_all(path, ignored);
    }
    scratch_made().clear();
  }
};

inline std::vector<std::filesystem::path>& scratch_made() {
  static const bool registered = [] {
    ::testing::UnitTest::GetInstance()->listeners().Append(new ScratchRemover);  // gtest owns it
    return true;
  }();
  static std::vector<std::filesystem::path> made;
  (void)registered;
  return made;
}

inline std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / scratch_name(name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  scratch_made().push_back(dir);
  return dir;
}

// Runs the groundhog binary with arguments (already quoted where needed).
inline Result groundhog(const std::string& args) {
  // CTest runs the cases in parallel: each gets files of its own.
  const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir());
  const std::filesystem::path out = dir / (scratch_name(name) + ".out");
  const std::filesystem::path err = dir / (scratch_name(name) + ".err");
  scratch_made().push_back(out);
  scratch_made().push_back(err);
  const std::string command =
      std::string(GROUNDHOG_BINARY) + " " + args + " >" + out.string() + " 2>" + err.string() + " </dev/null";
  const int status = std::system(command.c_str());
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace groundhog::testing
