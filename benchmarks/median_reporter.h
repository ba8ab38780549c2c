// A Google Benchmark console reporter that also keeps each benchmark's median real time and CPU time, for
// the summary lines printed after the run.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "bench_util.h"

namespace groundhog::bench {

class MedianReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      const std::string name = key(run);
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name == "median") {
        median_[name] = run.GetAdjustedRealTime();
        cpu_median_[name] = run.GetAdjustedCPUTime();
      } else if (run.run_type == Run::RT_Iteration) {
        single_[name].push_back(run.GetAdjustedRealTime());
        cpu_single_[name].push_back(run.GetAdjustedCPUTime());
      }
    }
  }

  /// The median of the repetitions of a benchmark, by its name and arguments ("BM_Tick/10"), in the
  /// benchmark's time unit; NaN when it did not run.
  double time(const std::string& name) const { return median_of(median_, single_, name); }
  /// The same of its CPU time, which the other programs on a shared machine lengthen less.
  double cpu_time(const std::string& name) const { return median_of(cpu_median_, cpu_single_, name); }

 private:
  static std::string key(const Run& run) {
    return run.run_name.args.empty() ? run.run_name.function_name
                                     : run.run_name.function_name + "/" + run.run_name.args;
  }
  static double median_of(const std::map<std::string, double>& medians,
                          const std::map<std::string, std::vector<double>>& singles,
                          const std::string& name) {
    if (const auto it = medians.find(name); it != medians.end()) return it->second;
    if (const auto it = singles.find(name); it != singles.end()) return median(it->second);
    return median({});
  }
  std::map<std::string, double> median_;
  std::map<std::string, std::vector<double>> single_;
  std::map<std::string, double> cpu_median_;
  std::map<std::string, std::vector<double>> cpu_single_;
};

}  // namespace groundhog::bench
