// What the benchmark programs share to measure: medians, a stopwatch, the process's memory, fresh child
// processes for clean peak-memory figures, and the summary lines tools/bench.sh collects.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace groundhog::bench {

/// The median of the finite values; NaN when there are none.
double median(std::vector<double> values);

/// Wall time since construction or the last restart() [s].
class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  void restart() { start_ = std::chrono::steady_clock::now(); }
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

/// CPU time this thread has used [s]: unlike wall time, it leaves out the time the thread waited while
/// other processes ran, which on a shared machine tells contention from cost.
double thread_cpu_seconds();

/// The process's resident memory now (VmRSS) and at its peak so far (VmHWM) [KiB], from /proc/self/status;
/// -1 where the kernel does not say.
std::int64_t resident_kib();
std::int64_t peak_resident_kib();

/// Runs this same program again as a fresh process with `args` (argv[1..]), waits for it and reads what it
/// printed as lines "key value". A fresh process starts with nothing of its parent's memory, so that its
/// peak is the measured work's own (plus the program and its libraries). Exits the program with a message
/// when the child fails.
std::map<std::string, double> run_child(const std::vector<std::string>& args);

/// A child's report line, for run_child to read.
void report(const std::string& key, double value);

/// The summary lines tools/bench.sh prints at the end: "figure NAME VALUE UNIT" and "ratio NAME VALUE".
void print_figure(const std::string& name, double value, const std::string& unit);
void print_ratio(const std::string& name, double value);

/// A file of the source tree, from its path relative to the project's root.
std::string source_file(const std::string& relative);

/// A CSV file written row by row; the folder must exist.
class CsvWriter {
 public:
  CsvWriter(const std::string& path, const std::vector<std::string>& columns);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  void row(const std::vector<double>& values);

 private:
  std::FILE* file_;
  std::size_t columns_;
  std::string path_;
};

}  // namespace groundhog::bench
