#include "render_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <groundhog/core/input_error.h>
#include <groundhog/io/atomic_file.h>
#include <groundhog/io/memory_file.h>
#include <groundhog/render/png.h>
#include <groundhog/render/v_map.h>
#include <groundhog/scenario/scenario.h>

namespace groundhog::app {

int render_memory(const RenderOptions& options) {
  const scenario::Scenario s = scenario::load_scenario(options.scenario);
  const conditioning::Memory memory = io::load_memory(options.memory);
  // Any keying draws: the layers are drawn as they are kept.
  const std::string mismatch = conditioning::find_mismatch(memory, s.run.grid, std::nullopt);
  if (!mismatch.empty()) throw InputError(options.memory + ": " + mismatch);
  // The layers to draw: those of the hours asked for (each weekday's, with weekday keying), else every
  // layer that has any V.
  std::vector<int> layers;
  for (int layer = 0; layer < memory.layer_count(); ++layer) {
    const int hour = memory.hour_of_layer(layer);
    const bool asked = std::find(options.hours.begin(), options.hours.end(), hour) != options.hours.end();
    if (options.hours.empty() ? memory.cell_count(layer) > 0 : asked) layers.push_back(layer);
  }

  std::error_code error;
  std::filesystem::create_directories(options.out, error);
  if (error) throw InputError("--out " + options.out + ": cannot create the folder: " + error.message());
  render::VMapStyle style;
  style.pixels_per_metre = options.pixels_per_metre;
  style.view = s.pictures.view;
  for (const int layer : layers) {
    render::VMapScene scene(memory, layer);
    scene.world = &s.run.sim.world;
    scene.conditioning = s.run.conditioning;
    scene.scenario_name = s.name;
    scene.day = -1;
    char name[48];
    if (memory.keying() == conditioning::LayerKeying::kWeekdayHour) {
      std::snprintf(name, sizeof name, "vmap_%s_h%02d.png",
                    std::string(weekday_name(memory.weekday_of_layer(layer))).c_str(),
                    memory.hour_of_layer(layer));
    } else {
      std::snprintf(name, sizeof name, "vmap_h%02d.png", memory.hour_of_layer(layer));
    }
    const std::filesystem::path path = std::filesystem::path(options.out) / name;
    io::write_file_atomically(path, render::encode_png(render::render_v_map(scene, style).image));
    std::printf("%s\n", path.string().c_str());
  }
  if (layers.empty())
    std::printf("no layer to draw: the memory holds no V%s\n",
                options.hours.empty() ? "" : " at those hours");
  return 0;
}

}  // namespace groundhog::app
