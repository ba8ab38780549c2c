#include "fuzz_entries.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include <groundhog/io/map_server.h>
#include <groundhog/io/memory_file.h>
#include <groundhog/io/model_file.h>
#include <groundhog/io/trajectory_file.h>
#include <groundhog/scenario/scenario.h>

namespace groundhog::fuzz {
namespace {

// A broken invariant: not InputError, so the fuzzer reports it as a crash and the regression test fails.
void require(bool condition, const char* what) {
  if (!condition) throw std::logic_error(what);
}

}  // namespace

void scenario_entry(const std::string& bytes, const std::filesystem::path& anchor) {
  const scenario::Scenario s = scenario::parse_scenario(bytes, anchor);
  const mission::RunConfig run = s.run;
  require(run.days >= 1, "a loaded scenario runs at least one day");
  require(run.grid.cell_size() > 0.0 && std::isfinite(run.grid.cell_size()), "the grid's cell size is sound");
  require(run.grid.origin().allFinite(), "the grid's origin is finite");
  require(std::isfinite(run.start_time), "the start time is finite");
}

void override_entry(const std::string& bytes, const std::filesystem::path& anchor) {
  std::vector<scenario::Override> overrides;
  for (std::size_t start = 0; start < bytes.size();) {
    const std::size_t end = std::min(bytes.find('\n', start), bytes.size());
    overrides.push_back(scenario::parse_override(bytes.substr(start, end - start)));
    start = end + 1;
  }
  const std::string base =
      "name: fuzz\nrobot: {start: [1, 1]}\nplaces: {desk: [3, 1]}\n"
      "missions: {errands: [{to: desk, at: [\"09:00\"]}]}\nconditioning: {beta: {danger: 0.4}}\n";
  const scenario::Scenario s = scenario::parse_scenario(base, anchor, overrides);
  require(s.run.days >= 1, "a loaded scenario runs at least one day");
  // What a run writes as resolved_scenario.yaml reads back.
  require(scenario::parse_scenario(s.resolved, anchor).name == s.name, "the resolved text loads back");
}

void memory_entry(const std::string& bytes) {
  // Another model's file, read on its own grid with the default configuration; saved, read and saved
  // again, it gives the same text.
  const conditioning::ModelKind kind = io::model_in(bytes, "fuzz.txt");
  if (kind != conditioning::ModelKind::kRescorlaWagner) {
    conditioning::LearningConfig learning;
    learning.model = kind;
    const conditioning::Grid grid = io::grid_in(bytes, "fuzz.txt");
    const auto truth =
        std::make_shared<const conditioning::GroundTruth>(grid, std::vector<conditioning::HarmRegion>{}, 0.0);
    const conditioning::ConditioningConfig config;
    const auto model = io::parse_model(bytes, "fuzz.txt", learning, config, grid, truth);
    const std::string text = io::format_model(*model);
    const auto again = io::parse_model(text, "formatted", learning, config, grid, truth);
    require(io::format_model(*again) == text, "a model's memory saved twice gives the same text");
    return;
  }
  const conditioning::Memory memory = io::parse_memory(bytes, "fuzz.txt");
  const std::string text = io::format_memory(memory);
  const conditioning::Memory again = io::parse_memory(text, "formatted");
  require(again == memory, "a memory saved and loaded again is the same memory");
  require(io::format_memory(again) == text, "a memory saved twice gives the same text");
}

void map_image_entry(const std::string& bytes) {
  io::MapMetadata metadata;
  metadata.image = "fuzz.pgm";
  const OccupancyGrid grid = io::decode_map_image(bytes, metadata, "fuzz.pgm");
  require(grid.width() >= 1 && grid.height() >= 1, "a decoded map has at least one pixel");
  require(
      grid.cells().size() == static_cast<std::size_t>(grid.width()) * static_cast<std::size_t>(grid.height()),
      "a decoded map has a cell for each pixel");
}

void trajectory_entry(const std::string& bytes) {
  const std::vector<sim::PedestrianTrack> tracks = io::parse_trajectories(bytes, "fuzz.txt");
  require(!tracks.empty(), "a loaded recording has a track");
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const sim::PedestrianTrack& track = tracks[i];
    require(i == 0 || tracks[i - 1].id < track.id, "tracks are sorted by pedestrian id");
    require(!track.t.empty() && track.t.size() == track.p.size(), "a track has as many times as positions");
    for (std::size_t k = 0; k < track.t.size(); ++k) {
      require(std::isfinite(track.t[k]) && track.t[k] >= 0.0, "sample times are finite and not negative");
      // Not strictly: frame ids 2^50 apart may round to one time, which the replay refuses later.
      require(k == 0 || track.t[k - 1] <= track.t[k], "sample times do not decrease");
      require(track.p[k].allFinite(), "positions are finite");
    }
  }
}

}  // namespace groundhog::fuzz
