// A Google Benchmark console reporter that also keeps each benchmark's median real time, for the summary
// lines printed after the run.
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
      } else if (run.run_type == Run::RT_Iteration) {
        single_[name].push_back(run.GetAdjustedRealTime());
      }
    }
  }

  /// The median of the repetitions of a benchmark, by its name and arguments ("BM_Tick/10"), in the
  /// benchmark's time unit; NaN when it did not run.
  double time(const std::string& name) const {
    if (const auto it = median_.find(name); it != median_.end()) return it->second;
    if (const auto it = single_.find(name); it != single_.end()) return median(it->second);
    return median({});
  }

 private:
  static std::string key(const Run& run) {
    return run.run_name.args.empty() ? run.run_name.function_name
                                     : run.run_name.function_name + "/" + run.run_name.args;
  }
  std::map<std::string, double> median_;
  std::map<std::string, std::vector<double>> single_;
};

}  // namespace groundhog::bench
