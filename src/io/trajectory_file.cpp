#include <algorithm>
#include <cassert>
#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <utility>

#include <groundhog/core/input_error.h>
#include <groundhog/io/atomic_file.h>
#include <groundhog/io/text_format.h>
#include <groundhog/io/trajectory_file.h>

namespace groundhog::io {
namespace {

constexpr std::size_t kColumns = 4;
// Beyond 2^53 a double no longer holds every integer, so a frame id there cannot be told whole or not.
constexpr double kMaxFrameId = 9007199254740992.0;

struct Sample {
  std::int64_t frame = 0;
  Eigen::Vector2d p = Eigen::Vector2d::Zero();  // [m]
};

class Parser {
 public:
  Parser(std::string_view text, const std::string& source) : lines_(text), source_(source) {}

  std::map<int, std::vector<Sample>> parse() {
    std::map<int, std::vector<Sample>> samples;
    std::set<std::pair<int, std::int64_t>> seen;  // (pedestrian, frame)
    while (lines_.next()) {
      const std::vector<std::string_view>& words = lines_.words();
      if (words.size() != kColumns) {
        fail("expected 4 columns 'frame pedestrian x y', found " + std::to_string(words.size()));
      }
      const double frame = whole(words[0], "frame id", -kMaxFrameId, kMaxFrameId);
      const double pedestrian = whole(words[1], "pedestrian id", INT_MIN, INT_MAX);
      const double x = finite(words[2], "x");
      const double y = finite(words[3], "y");
      Sample sample{static_cast<std::int64_t>(frame), {x, y}};
      const int id = static_cast<int>(pedestrian);
      if (!seen.insert({id, sample.frame}).second) {
        fail("pedestrian " + std::to_string(id) + " appears twice in frame " + std::to_string(sample.frame));
      }
      samples[id].push_back(sample);
    }
    if (samples.empty()) throw InputError::at(source_, 0, "no trajectory rows");
    return samples;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw InputError::at(source_, lines_.number(), message);
  }

  double finite(std::string_view word, const char* what) const {
    return read_number<double>(word, what, [this](const std::string& message) { fail(message); });
  }

  // Ids are integers, written "12" or "12.0" depending on the file.
  double whole(std::string_view word, const char* what, double min, double max) const {
    const double value = finite(word, what);
    if (std::floor(value) != value)
      fail(std::string(what) + " must be a whole number, not " + std::string(word));
    if (value < min || value > max) fail(std::string(what) + " is out of range: " + std::string(word));
    return value;
  }

  LineReader lines_;
  const std::string& source_;
};

}  // namespace

std::vector<sim::PedestrianTrack> parse_trajectories(const std::string& text, const std::string& source,
                                                     const TrajectoryTiming& timing) {
  assert(!find_problem(timing));
  std::map<int, std::vector<Sample>> samples = Parser(text, source).parse();

  std::int64_t first_frame = std::numeric_limits<std::int64_t>::max();
  for (const auto& [id, track] : samples) {
    for (const Sample& sample : track) first_frame = std::min(first_frame, sample.frame);
  }
  std::vector<sim::PedestrianTrack> tracks;
  tracks.reserve(samples.size());
  for (auto& [id, track] : samples) {
    std::sort(track.begin(), track.end(), [](const Sample& a, const Sample& b) { return a.frame < b.frame; });
    sim::PedestrianTrack& out = tracks.emplace_back();
    out.id = id;
    for (const Sample& sample : track) {
      const double steps = static_cast<double>(sample.frame - first_frame) / timing.frame_step;
      out.t.push_back(steps * timing.frame_period);
      out.p.push_back(sample.p);
    }
  }
  return tracks;
}

std::vector<sim::PedestrianTrack> load_trajectories(const std::filesystem::path& path,
                                                    const TrajectoryTiming& timing) {
  return parse_trajectories(read_file(path), path.string(), timing);
}

ConfigProblem find_problem(const TrajectoryTiming& t) {
  return std::move(ConfigCheck()
                       .in(t.frame_step, "frame_step", 1, 1'000'000)
                       .in(t.frame_period, "frame_period", 1e-3, 3600.0))
      .problem();
}

}  // namespace groundhog::io
