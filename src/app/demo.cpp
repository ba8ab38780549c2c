#include "demo.h"

#include <cstdio>
#include <vector>

#include <groundhog/conditioning/conditioning_unit.h>
#include <groundhog/io/memory_file.h>

namespace groundhog::app {
namespace {

using namespace groundhog::conditioning;

struct Step {
  Pose2 robot;
  std::vector<EventType> events;
};

class PrintingListener : public UpdateListener {
 public:
  void on_update(const Update& u) override {
    const Eigen::Vector2d centre = grid_->center(u.cell);
    std::printf("  %-8s %-10s cell (%d, %d) centred at (%.2f, %.2f)  V %7.4f -> %7.4f\n",
                update_kind_name(u.kind), std::string(event_name(u.event)).c_str(), u.cell.x, u.cell.y,
                centre.x(), centre.y(), u.v_before, u.v_after);
  }
  const Grid* grid_ = nullptr;
};

}  // namespace

int run_demo(const std::filesystem::path& out_dir) {
  const ConditioningConfig config;
  // The thesis's grid: origin (0, 0), 0.40 m cells, over the 4 m x 4 m corridor area.
  ConditioningUnit unit(config, Memory(Grid({0.0, 0.0}, 0.4, 10, 10), config.keying));
  PrintingListener listener;
  listener.grid_ = &unit.memory().grid();
  unit.set_listener(&listener);

  const double north = deg_to_rad(90.0);
  const std::vector<Step> steps = {
      {{1.60, 1.60, north}, {}},                      // driving up the corridor
      {{1.60, 1.95, north}, {EventType::kHitRight}},  // the box at the entrance, on the right
      {{1.60, 1.95, north}, {EventType::kHitRight}},  // pushed on and hit again the next second
      {{1.60, 1.80, north}, {}},                      // the reflex backs off
      {{1.20, 1.80, north}, {}},                      // around the box
      {{1.20, 2.60, 0.0}, {}},                        // to the goal on the left and back
      {{1.80, 2.20, -north}, {}},                     // one pass through the hit cell: 51 x 0.7 x 0.7
      {{1.80, 1.40, -north}, {}},                     // back at the start
  };

  std::printf(
      "groundhog conditioning demo: step 3 of the corridor experiment (Fig 5.9), one tick a second\n");
  for (std::size_t second = 0; second < steps.size(); ++second) {
    std::vector<Event> events;
    for (EventType type : steps[second].events) events.push_back({type, steps[second].robot, {}});
    const WeekTime now{0, Weekday::kMonday, 12.0 * kSecondsPerHour + static_cast<double>(second)};
    std::printf("t=%zus robot (%.2f, %.2f)\n", second, steps[second].robot.x(), steps[second].robot.y());
    unit.tick({now, steps[second].robot, events});
  }

  std::filesystem::create_directories(out_dir);
  const std::filesystem::path memory_path = out_dir / "memory.txt";
  io::save_memory(unit.memory(), memory_path);
  std::printf("memory written to %s\n", memory_path.string().c_str());
  return 0;
}

}  // namespace groundhog::app
