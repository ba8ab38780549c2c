// `groundhog export --format nav2`: masks that nav2's map_server reads back as the memory's V, pixel for
// pixel over the scenario's map.
#include <cmath>
#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <groundhog/io/map_server.h>
#include <groundhog/io/memory_file.h>

#include "app/cli_support.h"
#include "support/output_files.h"

namespace {

using groundhog::testing::groundhog;
using groundhog::testing::Result;
using groundhog::testing::scratch;
using groundhog::testing::slurp;
using ::testing::HasSubstr;

namespace fs = std::filesystem;
const fs::path kSource = GROUNDHOG_SOURCE_DIR;

// Two weekdays of a scenario, its memory.txt.
fs::path learn(const fs::path& dir, const fs::path& scenario) {
  const Result r = groundhog("run " + scenario.string() +
                             " --days 2 --quiet --set pictures.vmaps=none --out " + (dir / "run").string());
  EXPECT_EQ(r.code, 0) << r.err;
  return dir / "run" / "memory.txt";
}

// Every mask as nav2 reads it (mode scale) holds round(V) of the cell under each pixel's centre, over the
// source map's pixels: same size, resolution and origin (not 0 here: the SLAM room's).
TEST(Export, MasksReadBackAsTheMemorysVOverTheMapsPixels) {
  const fs::path dir = scratch("export_room");
  const fs::path scenario = kSource / "scenarios" / "bench" / "unseen_room.yaml";
  const fs::path memory_file = learn(dir, scenario);
  const Result r = groundhog("export " + memory_file.string() + " --scenario " + scenario.string() +
                             " --format nav2 --out " + (dir / "masks").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const groundhog::OccupancyGrid map =
      groundhog::io::load_map_server(kSource / "assets" / "maps" / "ekumen_hq_room_309.yaml");
  ASSERT_NE(map.origin().x(), 0.0);
  const groundhog::conditioning::Memory memory = groundhog::io::load_memory(memory_file);
  const groundhog::conditioning::Grid& grid = memory.grid();
  int graded = 0;
  for (int hour = 0; hour < 24; ++hour) {
    char name[32];
    std::snprintf(name, sizeof name, "mask_h%02d.yaml", hour);
    const groundhog::io::MapValues mask = groundhog::io::load_map_values(dir / "masks" / name);
    ASSERT_EQ(mask.width, map.width());
    ASSERT_EQ(mask.height, map.height());
    EXPECT_EQ(mask.resolution, map.resolution());
    EXPECT_EQ(mask.origin, map.origin());
    const int layer = memory.layer_of(groundhog::Weekday::kMonday, hour);
    for (int j = 0; j < mask.height; ++j) {
      for (int i = 0; i < mask.width; ++i) {
        const auto cell = grid.cell_of(map.center(i, j));
        const double v = cell ? memory.v(layer, *cell) : 0.0;
        const int value = mask.values[static_cast<std::size_t>(j) * mask.width + i];
        ASSERT_EQ(value, std::lround(v)) << hour << " " << i << " " << j;
        graded += value > 0 && value < 100;
      }
    }
  }
  EXPECT_GT(graded, 0);  // V between 0 and 100 reads back graded, not as occupied or free
  EXPECT_THAT(slurp(dir / "masks" / "masks.yaml"),
              HasSubstr("- {hour: 9, from: \"09:00\", yaml: mask_h09.yaml}"));
}

// Without a map the masks cover the memory's grid, a pixel a cell.
TEST(Export, WithoutAMapTheMasksAreTheGrid) {
  const fs::path dir = scratch("export_corridor");
  const fs::path scenario = kSource / "scenarios" / "corridor.yaml";
  const fs::path memory_file = learn(dir, scenario);
  const Result r = groundhog("export " + memory_file.string() + " --scenario " + scenario.string() +
                             " --hour 12 --out " + (dir / "masks").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const groundhog::conditioning::Memory memory = groundhog::io::load_memory(memory_file);
  const groundhog::io::MapValues mask = groundhog::io::load_map_values(dir / "masks" / "mask_h12.yaml");
  EXPECT_EQ(mask.width, memory.grid().cols());
  EXPECT_EQ(mask.height, memory.grid().rows());
  EXPECT_EQ(mask.resolution, memory.grid().cell_size());
  EXPECT_EQ(mask.origin, memory.grid().origin());
  EXPECT_FALSE(fs::exists(dir / "masks" / "mask_h11.yaml"));
}

// --ceiling C: V at or above C is lethal, below it scaled to C.
TEST(Export, AtTheCeilingVIsLethal) {
  const fs::path dir = scratch("export_ceiling");
  const fs::path scenario = kSource / "scenarios" / "corridor.yaml";
  const fs::path memory_file = learn(dir, scenario);
  const Result r = groundhog("export " + memory_file.string() + " --scenario " + scenario.string() +
                             " --ceiling 10 --out " + (dir / "masks").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const groundhog::conditioning::Memory memory = groundhog::io::load_memory(memory_file);
  for (int hour = 0; hour < 24; ++hour) {
    char name[32];
    std::snprintf(name, sizeof name, "mask_h%02d.yaml", hour);
    const groundhog::io::MapValues mask = groundhog::io::load_map_values(dir / "masks" / name);
    const int layer = memory.layer_of(groundhog::Weekday::kMonday, hour);
    for (int y = 0; y < mask.height; ++y)
      for (int x = 0; x < mask.width; ++x) {
        const double v = memory.v(layer, {x, y});
        EXPECT_EQ(mask.values[static_cast<std::size_t>(y) * mask.width + x],
                  std::lround(std::min(v, 10.0) / 10.0 * 100.0));
      }
  }
}

TEST(Export, RefusesAWeekdayForAMemoryKeyedByTheHour) {
  const fs::path dir = scratch("export_weekday");
  const fs::path scenario = kSource / "scenarios" / "corridor.yaml";
  const fs::path memory_file = learn(dir, scenario);
  const Result r = groundhog("export " + memory_file.string() + " --scenario " + scenario.string() +
                             " --weekday Tue --out " + (dir / "masks").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("keys its maps by the hour alone"));
  EXPECT_FALSE(fs::exists(dir / "masks"));
}

}  // namespace
