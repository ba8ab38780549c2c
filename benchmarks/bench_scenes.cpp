#include "bench_scenes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include <groundhog/conditioning/rescorla_wagner.h>
#include <groundhog/core/random.h>

#include "bench_util.h"

namespace groundhog::bench {
namespace {

constexpr double kFloorSide = 40.0;        // [m]
constexpr double kFloorCell = 0.1;         // [m], the free floor's map cells
constexpr double kFlowMargin = 1.0;        // [m] the flows start and end this far inside the floor
constexpr double kSpeedMean = 1.15;        // [m/s], CrowdFlowConfig's default (zara01's median)
constexpr double kSpeedSpread = 0.15;      // [m/s]
constexpr double kLateralSpread = 0.5;     // [m]: people walk side by side, not in single file
constexpr double kRoomPitch = 10.0;        // [m]
constexpr double kBuildingCell = 0.5;      // [m]
constexpr double kDoorWidth = 2.0;         // [m]
constexpr double kConditioningCell = 0.4;  // [m], the thesis's cell

double hours(double h) { return h * kSecondsPerHour; }

// A conditioning grid of the thesis's cells covering [0, side]^2 and one cell beyond.
conditioning::Grid grid_over(double side) {
  const auto cells = static_cast<std::int32_t>(std::ceil(side / kConditioningCell)) + 2;
  return conditioning::Grid({-kConditioningCell, -kConditioningCell}, kConditioningCell, cells, cells);
}

mission::RunConfig base_config(OccupancyGrid map, const Pose2& start, double side) {
  mission::RunConfig c;
  c.sim.world.map = std::make_shared<const OccupancyGrid>(std::move(map));
  c.sim.robot.start = start;
  c.grid = grid_over(side);
  c.missions.dock = start;
  c.seed = 11;
  return c;
}

}  // namespace

scenario::Scenario office_week() {
  return scenario::load_scenario(source_file("scenarios/office_week.yaml"));
}

scenario::Scenario gdc_week() { return scenario::load_scenario(source_file("scenarios/gdc_week.yaml")); }

DriveTask gdc_drive(std::int64_t day, double time_of_day) { return gdc_drive(gdc_week(), day, time_of_day); }

DriveTask gdc_drive(const scenario::Scenario& s, std::int64_t day, double time_of_day) {
  DriveTask task;
  const auto minutes = static_cast<int>(time_of_day / 60.0);
  char name[32];
  std::snprintf(name, sizeof name, "gdc_%02d%02d", minutes / 60, minutes % 60);
  task.name = name;
  task.config = s.run;
  task.start_time = WorkCalendar::start_of_day(day) + time_of_day;
  const auto at = [&s](const char* place) { return s.places.at(place).p_W; };
  task.goals = {at("meeting"), at("dock"), at("kitchen"), at("dock"),
                at("printer"), at("dock"), at("lab"),     at("dock")};
  task.config.sim.robot.start = s.places.at("dock");
  return task;
}

DriveTask office_drive(std::int64_t day, double time_of_day) {
  return office_drive(office_week(), day, time_of_day);
}

DriveTask office_drive(const scenario::Scenario& s, std::int64_t day, double time_of_day) {
  DriveTask task;
  task.config = s.run;
  task.start_time = WorkCalendar::start_of_day(day) + time_of_day;
  const auto at = [&s](const char* place) { return s.places.at(place).p_W; };
  if (time_of_day < hours(10.0)) {
    task.name = "office_0830";
    task.goals = {at("reception"), at("dock"), at("workshop"), at("dock"), at("storeroom"), at("dock")};
  } else {
    task.name = "office_1215";
    task.goals = {at("storeroom"), at("dock"), at("workshop"), at("dock"), at("reception"), at("dock")};
  }
  task.config.sim.robot.start = s.places.at("dock");
  return task;
}

double crowd_seconds_per_metre() {
  // E[1 / speed] for speed = mean + spread * z, z standard normal, clamped to +-2 spreads (CrowdFlow's
  // rule): Simpson's rule inside, the tails' mass at the bounds.
  const auto inverse = [](double z) { return 1.0 / (kSpeedMean + kSpeedSpread * z); };
  const auto density = [](double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * kPi); };
  constexpr int kSteps = 2000;
  const double h = 4.0 / kSteps;
  double inside = 0.0;
  for (int i = 0; i <= kSteps; ++i) {
    const double z = -2.0 + h * i;
    const double w = i == 0 || i == kSteps ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    inside += w * density(z) * inverse(z);
  }
  inside *= h / 3.0;
  const double tail = 0.5 * std::erfc(2.0 / std::sqrt(2.0));  // P(z > 2), the same below -2
  return inside + tail * (inverse(-2.0) + inverse(2.0));
}

DriveTask crowd_floor(int people) {
  const int n = static_cast<int>(std::lround(kFloorSide / kFloorCell));
  OccupancyGrid map(n, n, kFloorCell, Eigen::Vector2d::Zero(),
                    std::vector<Occupancy>(static_cast<std::size_t>(n) * n, Occupancy::kFree));
  DriveTask task;
  task.name = "crowd_" + std::to_string(people);
  task.config = base_config(std::move(map), Pose2(4.0, 4.0, 0.0), kFloorSide);
  // Flows from 07:00 to 10:00, the drive from 08:00: by then everyone who walks has been walking a while.
  task.start_time = hours(8.0);
  const double lo = kFlowMargin;
  const double hi = kFloorSide - kFlowMargin;
  const double walk = (hi - lo) * crowd_seconds_per_metre();  // [s] mean time on the floor
  constexpr int kFlows = 8;
  for (int k = 0; k < kFlows; ++k) {
    const double at = kFloorSide * (1 + k % 4) / 5.0;  // 8, 16, 24, 32 m
    const bool along_x = k < 4;
    const bool forward = k % 2 == 0;
    Eigen::Vector2d a = along_x ? Eigen::Vector2d(lo, at) : Eigen::Vector2d(at, lo);
    Eigen::Vector2d b = along_x ? Eigen::Vector2d(hi, at) : Eigen::Vector2d(at, hi);
    if (!forward) std::swap(a, b);
    sim::CrowdFlowConfig flow;
    flow.route = {a, b};
    flow.window.from = hours(7.0);
    flow.window.to = hours(10.0);
    // Little's law: present = rate x stay.
    flow.spawn_rate.fill(static_cast<double>(people) / (kFlows * walk));
    flow.speed_mean = kSpeedMean;
    flow.speed_spread = kSpeedSpread;
    flow.lateral_spread = kLateralSpread;
    task.config.sim.world.crowd_flows.push_back(flow);
  }
  task.goals = {{36.0, 4.0}, {36.0, 36.0}, {4.0, 36.0}, {4.0, 4.0}, {20.0, 20.0}, {4.0, 4.0}};
  return task;
}

DriveTask generated_building(double side, std::uint64_t seed) {
  const int n = static_cast<int>(std::lround(side / kBuildingCell));
  std::vector<Occupancy> cells(static_cast<std::size_t>(n) * n, Occupancy::kFree);
  const auto block = [&](double x0, double y0, double x1, double y1) {
    const int i0 = std::clamp(static_cast<int>(std::floor(x0 / kBuildingCell)), 0, n);
    const int j0 = std::clamp(static_cast<int>(std::floor(y0 / kBuildingCell)), 0, n);
    const int i1 = std::clamp(static_cast<int>(std::ceil(x1 / kBuildingCell)), 0, n);
    const int j1 = std::clamp(static_cast<int>(std::ceil(y1 / kBuildingCell)), 0, n);
    for (int j = j0; j < j1; ++j) {
      for (int i = i0; i < i1; ++i) cells[static_cast<std::size_t>(j) * n + i] = Occupancy::kOccupied;
    }
  };
  const int rooms = static_cast<int>(std::ceil(side / kRoomPitch));
  // Walls on every multiple of the pitch and on the far edges, each with a door in the middle of every
  // room's side (none on the outer walls).
  for (int k = 0; k <= rooms; ++k) {
    const double at = std::min(k * kRoomPitch, side - kBuildingCell);
    const bool outer = k == 0 || k == rooms;
    for (int r = 0; r < rooms; ++r) {
      const double from = r * kRoomPitch;
      const double to = std::min((r + 1) * kRoomPitch, side);
      const double door_lo = 0.5 * (from + to) - 0.5 * kDoorWidth;
      const double door_hi = 0.5 * (from + to) + 0.5 * kDoorWidth;
      if (outer || to - from < 2.0 * kDoorWidth) {
        block(at, from, at + kBuildingCell, to);
        block(from, at, to, at + kBuildingCell);
      } else {
        block(at, from, at + kBuildingCell, door_lo);
        block(at, door_hi, at + kBuildingCell, to);
        block(from, at, door_lo, at + kBuildingCell);
        block(door_hi, at, to, at + kBuildingCell);
      }
    }
  }
  // A block of furniture 1 m x 1.5 m in one quarter of each full room, off the lines from the centre to the
  // doors.
  Random draw(mix_seed(seed));
  for (int ry = 0; ry < rooms; ++ry) {
    for (int rx = 0; rx < rooms; ++rx) {
      if ((rx + 1) * kRoomPitch > side || (ry + 1) * kRoomPitch > side) continue;
      const double cx = rx * kRoomPitch + (draw.uniform() < 0.5 ? 2.5 : 7.5) + draw.uniform(-0.5, 0.5);
      const double cy = ry * kRoomPitch + (draw.uniform() < 0.5 ? 2.5 : 7.5) + draw.uniform(-0.5, 0.5);
      block(cx - 0.5, cy - 0.75, cx + 0.5, cy + 0.75);
    }
  }
  DriveTask task;
  task.name = "building_" + std::to_string(static_cast<int>(side));
  task.config = base_config(OccupancyGrid(n, n, kBuildingCell, Eigen::Vector2d::Zero(), std::move(cells)),
                            Pose2(5.25, 5.25, 0.0), side);
  task.start_time = hours(9.0);
  task.goals = {{15.25, 5.25}, {15.25, 15.25}, {5.25, 15.25}, {5.25, 5.25}};
  return task;
}

conditioning::Memory filled_memory(const conditioning::Grid& grid, conditioning::LayerKeying keying,
                                   std::int64_t cells_per_layer, std::uint64_t seed) {
  conditioning::Memory memory(grid, keying);
  Random draw(mix_seed(seed));
  const std::int64_t wanted = std::min(cells_per_layer, grid.cell_count());
  for (int layer = 0; layer < memory.layer_count(); ++layer) {
    for (std::int64_t stored = 0; stored < wanted;) {
      const auto index = static_cast<std::int64_t>(draw.uniform() * static_cast<double>(grid.cell_count()));
      const conditioning::CellIndex cell = grid.from_linear(index);
      if (memory.find(layer, cell) != nullptr) continue;
      memory.store(layer, cell,
                   conditioning::CellState(draw.uniform(1.0, 100.0), {conditioning::EventType::kHitFront}));
      ++stored;
    }
  }
  return memory;
}

std::vector<std::vector<MonthVisit>> month_visits(const conditioning::Grid& grid, std::int64_t cells_per_hour,
                                                  std::uint64_t seed) {
  Random draw(mix_seed(seed));
  const std::int64_t wanted = std::min(cells_per_hour, grid.cell_count());
  std::vector<std::vector<MonthVisit>> hours(kHoursPerDay);
  for (std::vector<MonthVisit>& visits : hours) {
    // The cells drawn so far, in one block that goes back to the system when freed (glibc maps blocks this
    // large apart), so that the memory filled next does not reuse it.
    std::vector<bool> drawn(static_cast<std::size_t>(grid.cell_count()));
    while (static_cast<std::int64_t>(visits.size()) < wanted) {
      const auto index = static_cast<std::int64_t>(draw.uniform() * static_cast<double>(grid.cell_count()));
      if (drawn[static_cast<std::size_t>(index)]) continue;
      drawn[static_cast<std::size_t>(index)] = true;
      visits.push_back({grid.from_linear(index),
                        conditioning::kAllEventTypes[draw.next() % conditioning::kEventTypeCount]});
    }
  }
  return hours;
}

conditioning::Memory month_memory(const std::vector<std::vector<MonthVisit>>& visits,
                                  const conditioning::Grid& grid,
                                  const conditioning::ConditioningConfig& config, int weekdays) {
  conditioning::Memory memory(grid, config.keying);
  for (int day = 0; day < weekdays; ++day) {
    for (int hour = 0; hour < kHoursPerDay; ++hour) {
      const int layer = memory.layer_of(static_cast<Weekday>(day % kWeekdayCount), hour);
      for (const MonthVisit& visit : visits[static_cast<std::size_t>(hour)]) {
        memory.update(layer, visit.cell, [&](conditioning::CellState& state) {
          state.v = conditioning::rescorla_wagner(state.v, config.alpha, config.beta_of(visit.type),
                                                  config.lambda_present);
          if (state.count_of(visit.type) < config.max_entries_per_type) state.add_entry(visit.type);
        });
      }
    }
  }
  return memory;
}

}  // namespace groundhog::bench
