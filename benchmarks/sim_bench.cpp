// The simulator's physics step on a shipped scenario, with its crowds active.
#include <benchmark/benchmark.h>

#include <groundhog/scenario/scenario.h>
#include <groundhog/sim/simulation.h>

namespace groundhog {
namespace {

const char* kOffice = GROUNDHOG_SOURCE_DIR "/scenarios/office_week.yaml";

// One Simulation::step of office_week at a time of day [h], the robot driving a slow circle.
void BM_OfficeStep(benchmark::State& state) {
  const scenario::Scenario s = scenario::load_scenario(kOffice);
  const double at = static_cast<double>(state.range(0)) * kSecondsPerHour / 10.0;
  sim::Simulation sim(s.sim, s.run.seed, WorkCalendar(s.run.start_weekday), at);
  for (int i = 0; i < 600; ++i) sim.step({0.3, 0.2});  // let the crowd build up
  for (auto _ : state) sim.step({0.3, 0.2});
  state.counters["people"] = static_cast<double>(sim.world().people().size());
}
BENCHMARK(BM_OfficeStep)->Arg(85)->Arg(125)->Arg(150)->ArgName("hour_x10");

}  // namespace
}  // namespace groundhog

BENCHMARK_MAIN();
