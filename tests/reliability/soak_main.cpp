// The soak: weeks of weekdays of a scenario (the office week by default) in one run, checking as it goes
// that the robot's pose is finite and in free space of the static map, that every V stays within 0..100,
// and that the process's memory stays flat once the first days have warmed it up.
// Usage: groundhog_soak [DAYS [SCENARIO]]; tools/soak.sh builds it with the sanitizers and runs it.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>
#include <vector>

#include <groundhog/conditioning/rescorla_wagner_model.h>
#include <groundhog/core/input_error.h>
#include <groundhog/mission/weekday_runner.h>
#include <groundhog/scenario/scenario.h>

namespace groundhog::reliability {
namespace {

// The resident set may grow after day 2 by at most this much, plus kRssGrowthFraction of what it was then:
// the learned memory, the crowd caches and the allocator's pools are warm by then, and what is left is a
// few cells of V and fragmentation, not megabytes a day.
constexpr double kRssGrowthAllowanceMb = 24.0;
constexpr double kRssGrowthFraction = 0.10;
// Days that warm the process up before its memory must be flat.
constexpr std::int64_t kWarmUpDays = 2;
// Failures printed before the rest are only counted.
constexpr int kFailuresShown = 20;

// The resident set of this process [MB], from /proc; 0 where there is no /proc.
double resident_mb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.starts_with("VmRSS:")) return std::strtod(line.c_str() + 6, nullptr) / 1024.0;
  }
  return 0.0;
}

struct RssSample {
  std::int64_t day = 0;  // 0-based, of the run
  double mb = 0.0;
};

// Checks the invariants each simulated second the runner reports, and samples the memory each hour.
class SoakChecker : public mission::RunObserver {
 public:
  SoakChecker(const scenario::Scenario& s, const mission::WeekdayRunner& runner)
      : scenario_(s), runner_(runner), calendar_(s.run.calendar()) {}

  void on_update(const conditioning::Update& u) override {
    ++updates_;
    if (!(u.v_before >= 0.0 && u.v_before <= 100.0 && u.v_after >= 0.0 && u.v_after <= 100.0))
      fail(u.time.day,
           "an update takes V from " + std::to_string(u.v_before) + " to " + std::to_string(u.v_after));
  }

  void on_progress(double t, const mission::DayStats& today) override {
    ++seconds_;
    const Pose2 truth = runner_.simulation().true_pose();
    const Pose2 believed = runner_.simulation().pose();
    if (!truth.p_W.allFinite() || !std::isfinite(truth.theta) || !believed.p_W.allFinite() ||
        !std::isfinite(believed.theta)) {
      fail(today.day, "a pose is not finite");
    } else if (const auto& map = scenario_.run.sim.world.map) {
      const auto cell = map->cell_of(truth.p_W);
      if (!cell) {
        fail(today.day, "the robot is off the map at " + where(truth));
      } else if (map->at(cell->x(), cell->y()) != Occupancy::kFree) {
        fail(today.day, std::string("the robot stands in an ") +
                            (map->at(cell->x(), cell->y()) == Occupancy::kOccupied ? "occupied" : "unknown") +
                            " cell of the map at " + where(truth));
      }
    }
    const auto hour = static_cast<std::int64_t>(std::floor(t / kSecondsPerHour));
    if (hour != last_hour_) {
      last_hour_ = hour;
      hourly(today.day);
    }
  }

  void on_day_end(const mission::DayStats& d) override {
    hourly(d.day);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    std::printf(
        "day %3lld %s: %3d/%3d errands, %3d bumps, %3d dangers, %5zu cells, VmRSS %7.1f MB, %6.1f s\n",
        static_cast<long long>(d.day + 1 - scenario_.run.first_day),
        std::string(weekday_name(d.weekday)).c_str(), d.errands_ok, d.errands, d.bumps, d.dangers,
        runner_.model().stored_count(), rss_.back().mb, wall);
    std::fflush(stdout);
  }

  // The verdict, printed; true when every check held.
  bool report() const {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    double low = rss_.empty() ? 0.0 : rss_.front().mb;
    double warm = 0.0;   // the largest sample up to the end of the warm-up days
    double later = 0.0;  // the largest one after them
    for (const RssSample& sample : rss_) {
      low = std::min(low, sample.mb);
      double& top = sample.day - scenario_.run.first_day < kWarmUpDays ? warm : later;
      top = std::max(top, sample.mb);
    }
    const double bound = warm + kRssGrowthAllowanceMb + kRssGrowthFraction * warm;
    std::printf(
        "soak: %zu weekdays of %s in %.1f s wall; %lld seconds and %lld V updates checked, %zu memory "
        "samples\n",
        runner_.days().size(), scenario_.name.c_str(), wall, seconds_, updates_, rss_.size());
    std::printf(
        "VmRSS: lowest %.1f MB, highest in the first %lld days %.1f MB, highest after them %.1f MB (bound "
        "%.1f MB)\n",
        low, static_cast<long long>(kWarmUpDays), warm, later, bound);
    bool ok = failures_ == 0;
    if (runner_.days().size() > static_cast<std::size_t>(kWarmUpDays) && later > bound) {
      std::printf("FAIL: the memory grows after day %lld\n", static_cast<long long>(kWarmUpDays));
      ok = false;
    }
    if (failures_ > 0) std::printf("FAIL: %lld invariant violations\n", failures_);
    std::printf("%s\n", ok ? "soak passed" : "soak FAILED");
    return ok;
  }

 private:
  void hourly(std::int64_t day) {
    rss_.push_back({day, resident_mb()});
    const conditioning::Memory& memory = conditioning::memory_of(runner_.model());
    for (int layer = 0; layer < memory.layer_count(); ++layer) {
      memory.for_each_cell(layer, [&](conditioning::CellIndex cell, const conditioning::CellState& state) {
        if (!(state.v >= 0.0 && state.v <= 100.0))
          fail(day, "cell (" + std::to_string(cell.x) + ", " + std::to_string(cell.y) + ") of layer " +
                        std::to_string(layer) + " holds V " + std::to_string(state.v));
      });
    }
  }

  std::string where(const Pose2& pose) const {
    const WeekTime now = calendar_.at(runner_.time());
    char text[128];
    std::snprintf(text, sizeof text, "(%.3f, %.3f) on day %lld at %.0f s", pose.x(), pose.y(),
                  static_cast<long long>(now.day + 1), now.second_of_day);
    return text;
  }

  void fail(std::int64_t day, const std::string& what) {
    if (++failures_ <= kFailuresShown)
      std::printf("FAIL day %lld: %s\n", static_cast<long long>(day + 1), what.c_str());
  }

  const scenario::Scenario& scenario_;
  const mission::WeekdayRunner& runner_;
  WorkCalendar calendar_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  std::int64_t last_hour_ = -1;
  long long seconds_ = 0;
  long long updates_ = 0;
  long long failures_ = 0;
  std::vector<RssSample> rss_;
};

// Runs the soak; the exit code of main.
int soak(int days, const std::string& file) {
  const scenario::Scenario s =
      scenario::load_scenario(file, {scenario::parse_override("run.days=" + std::to_string(days))});
  mission::WeekdayRunner runner(s.run);
  SoakChecker checker(s, runner);
  runner.set_observer(&checker);
  std::printf("soak: %d weekdays of %s\n", days, s.name.c_str());
  std::fflush(stdout);
  runner.run();
  return checker.report() ? 0 : 1;
}

}  // namespace
}  // namespace groundhog::reliability

int main(int argc, char** argv) {
  try {
    const int days = argc > 1 ? std::atoi(argv[1]) : 20;
    const std::string file =
        argc > 2 ? argv[2] : std::string(GROUNDHOG_SOURCE_DIR) + "/scenarios/office_week.yaml";
    if (days < 1) {
      std::fprintf(stderr, "usage: groundhog_soak [DAYS [SCENARIO]], DAYS >= 1\n");
      return 2;
    }
    return groundhog::reliability::soak(days, file);
  } catch (const groundhog::InputError& e) {
    std::fprintf(stderr, "groundhog_soak: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "groundhog_soak: %s\n", e.what());
    return 1;
  }
}
