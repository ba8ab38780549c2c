// The once-a-second conditioning tick with 0, 1, 10 and 1000 buffered events, over the depot's extent.
// Ends with the cost of a tick and of an event in it:
//   figure tick_ns_0_events X ns       a tick with no event (the robot's cell lowered, if it holds V)
//   figure tick_ns_per_event_10 X ns   a tick of 10 events over 10, and of 1000 over 1000
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <groundhog/conditioning/conditioning_unit.h>

#include "bench_util.h"
#include "median_reporter.h"

namespace groundhog::conditioning {
namespace {

constexpr int kRepetitions = 5;

void BM_Tick(benchmark::State& state) {
  const auto event_count = static_cast<int>(state.range(0));
  const ConditioningConfig config;
  // The depot map's extent (30.2 m x 15.35 m) at the thesis's 0.40 m cells.
  ConditioningUnit unit(config, Memory(Grid({0.0, 0.0}, 0.4, 76, 39), config.keying));
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> x(0.5, 29.5), y(0.5, 15.0), heading(-kPi, kPi);
  std::uniform_int_distribution<int> type(0, kEventTypeCount - 1);

  // Several seconds' worth of distinct event sets, cycled, so that cells are created, raised and lowered.
  constexpr int kSets = 64;
  std::vector<std::vector<Event>> sets(kSets);
  std::vector<Pose2> robots(kSets);
  for (int s = 0; s < kSets; ++s) {
    robots[s] = Pose2(x(rng), y(rng), heading(rng));
    for (int i = 0; i < event_count; ++i) {
      sets[s].push_back({static_cast<EventType>(type(rng)), Pose2(x(rng), y(rng), heading(rng)), {}});
    }
  }
  double t = 8 * kSecondsPerHour;
  int s = 0;
  for (auto _ : state) {
    const WeekTime now{0, Weekday::kMonday, t};
    benchmark::DoNotOptimize(unit.tick({now, robots[s], sets[s]}));
    t = t + 1.0 < kSecondsPerDay ? t + 1.0 : 0.0;
    s = (s + 1) % kSets;
  }
  state.SetItemsProcessed(state.iterations() * event_count);
  state.counters["cells"] = static_cast<double>(unit.model().stored_count());
}
BENCHMARK(BM_Tick)
    ->Arg(0)
    ->Arg(1)
    ->Arg(10)
    ->Arg(1000)
    ->Repetitions(kRepetitions)
    ->ReportAggregatesOnly(true)
    ->UseRealTime();

int run(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  bench::MedianReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  bench::print_figure("tick_ns_0_events", reporter.time("BM_Tick/0"), "ns");
  bench::print_figure("tick_ns_1_event", reporter.time("BM_Tick/1"), "ns");
  for (const int n : {10, 1000}) {
    bench::print_figure("tick_ns_per_event_" + std::to_string(n),
                        reporter.time("BM_Tick/" + std::to_string(n)) / n, "ns");
  }
  benchmark::Shutdown();
  return 0;
}

}  // namespace
}  // namespace groundhog::conditioning

int main(int argc, char** argv) { return groundhog::conditioning::run(argc, argv); }
