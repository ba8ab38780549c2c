#include "render_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <groundhog/conditioning/rescorla_wagner_model.h>
#include <groundhog/core/input_error.h>
#include <groundhog/io/atomic_file.h>
#include <groundhog/io/memory_file.h>
#include <groundhog/io/model_file.h>
#include <groundhog/mission/calendar_truth.h>
#include <groundhog/render/png.h>
#include <groundhog/render/v_map.h>
#include <groundhog/scenario/scenario.h>

namespace groundhog::app {

std::unique_ptr<conditioning::LearningModel> load_any_memory(const std::string& path,
                                                             mission::RunConfig run) {
  const std::string text = io::read_file(path);
  run.learning.model = io::model_in(text, path);
  if (run.learning.model != conditioning::ModelKind::kRescorlaWagner)
    return io::parse_model(text, path, run.learning, run.conditioning, run.grid, mission::model_truth(run));
  conditioning::Memory memory = io::parse_memory(text, path);
  const std::string mismatch = conditioning::find_mismatch(memory, run.grid, std::nullopt);
  if (!mismatch.empty()) throw InputError(path + ": " + mismatch);
  conditioning::ConditioningConfig as_kept = run.conditioning;
  as_kept.keying = memory.keying();
  return std::make_unique<conditioning::RescorlaWagnerModel>(as_kept, std::move(memory));
}

int render_memory(const RenderOptions& options) {
  const scenario::Scenario s = scenario::load_scenario(options.scenario);
  const std::unique_ptr<conditioning::LearningModel> model = load_any_memory(options.memory, s.run);
  // The maps to draw: those of the hours asked for (each weekday's, when the model tells weekdays apart),
  // else every hour's that has any V.
  const bool by_weekday = model->cost_map(WeekTime{}).weekday.has_value();
  std::vector<conditioning::CostMap> maps;
  for (int d = 0; d < (by_weekday ? kWeekdayCount : 1); ++d) {
    for (int hour = 0; hour < kHoursPerDay; ++hour) {
      const bool asked = std::find(options.hours.begin(), options.hours.end(), hour) != options.hours.end();
      conditioning::CostMap map = model->cost_map({d, static_cast<Weekday>(d), hour * kSecondsPerHour});
      if (options.hours.empty() ? !map.empty() : asked) maps.push_back(std::move(map));
    }
  }

  std::error_code error;
  std::filesystem::create_directories(options.out, error);
  if (error) throw InputError("--out " + options.out + ": cannot create the folder: " + error.message());
  render::VMapStyle style;
  style.pixels_per_metre = options.pixels_per_metre;
  style.view = s.pictures.view;
  for (conditioning::CostMap& map : maps) {
    char name[48];
    if (map.weekday) {
      std::snprintf(name, sizeof name, "vmap_%s_h%02d.png", std::string(weekday_name(*map.weekday)).c_str(),
                    map.hour);
    } else {
      std::snprintf(name, sizeof name, "vmap_h%02d.png", map.hour);
    }
    render::VMapScene scene(std::move(map));
    scene.world = &s.run.sim.world;
    scene.conditioning = s.run.conditioning;
    scene.scenario_name = s.name;
    scene.day = -1;
    const std::filesystem::path path = std::filesystem::path(options.out) / name;
    io::write_file_atomically(path, render::encode_png(render::render_v_map(scene, style).image));
    std::printf("%s\n", path.string().c_str());
  }
  if (maps.empty())
    std::printf("no layer to draw: the memory holds no V%s\n",
                options.hours.empty() ? "" : " at those hours");
  return 0;
}

}  // namespace groundhog::app
