#include "bench_util.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

namespace groundhog::bench {
namespace {

std::int64_t status_kib(const std::string& key) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind(key + ":", 0) == 0) return std::strtoll(line.c_str() + key.size() + 1, nullptr, 10);
  }
  return -1;
}

[[noreturn]] void fail(const std::string& message) {
  std::fprintf(stderr, "benchmark: %s\n", message.c_str());
  std::exit(1);
}

}  // namespace

double median(std::vector<double> values) {
  std::erase_if(values, [](double x) { return !std::isfinite(x); });
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::int64_t resident_kib() { return status_kib("VmRSS"); }
std::int64_t peak_resident_kib() { return status_kib("VmHWM"); }

std::map<std::string, double> run_child(const std::vector<std::string>& args) {
  std::fflush(stdout);
  std::fflush(stderr);
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) fail("pipe failed");
  const pid_t pid = fork();
  if (pid < 0) fail("fork failed");
  if (pid == 0) {
    dup2(pipe_fds[1], STDOUT_FILENO);
    close(pipe_fds[0]);
    close(pipe_fds[1]);
    std::vector<std::string> all = {"benchmark-child"};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv("/proc/self/exe", argv.data());
    _exit(127);
  }
  close(pipe_fds[1]);
  std::string output;
  char buffer[4096];
  for (ssize_t n; (n = read(pipe_fds[0], buffer, sizeof buffer)) > 0;)
    output.append(buffer, static_cast<std::size_t>(n));
  close(pipe_fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  std::string joined;
  for (const std::string& a : args) joined += " " + a;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) fail("child failed:" + joined);
  std::map<std::string, double> values;
  std::istringstream lines(output);
  std::string key;
  double value = 0.0;
  while (lines >> key >> value) values[key] = value;
  return values;
}

void report(const std::string& key, double value) { std::printf("%s %.17g\n", key.c_str(), value); }

void print_figure(const std::string& name, double value, const std::string& unit) {
  std::printf("figure %s %.6g %s\n", name.c_str(), value, unit.c_str());
}

void print_ratio(const std::string& name, double value) {
  std::printf("ratio %s %.3f\n", name.c_str(), value);
}

std::string source_file(const std::string& relative) {
  return std::string(GROUNDHOG_SOURCE_DIR) + "/" + relative;
}

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns)
    : file_(std::fopen(path.c_str(), "w")), columns_(columns.size()), path_(path) {
  if (file_ == nullptr) fail("cannot write " + path);
  for (std::size_t i = 0; i < columns.size(); ++i)
    std::fprintf(file_, "%s%s", i ? "," : "", columns[i].c_str());
  std::fprintf(file_, "\n");
}

CsvWriter::~CsvWriter() { std::fclose(file_); }

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != columns_) fail("a row of " + path_ + " has the wrong number of values");
  for (std::size_t i = 0; i < values.size(); ++i) std::fprintf(file_, "%s%.6g", i ? "," : "", values[i]);
  std::fprintf(file_, "\n");
  std::fflush(file_);
}

}  // namespace groundhog::bench
