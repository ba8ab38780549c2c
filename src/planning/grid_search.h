#pragma once

// The A* search over the planning grid, with its tiles and its queue; private to the planning module.

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "bump_obstacles.h"
#include "learned_cost.h"
#include "search_tiles.h"
#include "static_planes.h"

namespace groundhog::planning::detail {

// The layers a search tile is filled from when a search first reaches it.
struct TileSources {
  const StaticPlanes& planes;
  const LearnedCost& learned;
  const BumpObstacles& bumps;
};

struct QueueEntry {
  std::uint64_t key;  // the bits of f = g + heuristic, a double >= 0: they order as f does
  std::int32_t x;     // padded column and row of the cell
  std::int32_t y;
};
inline constexpr std::size_t kQueueSlots = 1024;  // the queue's ring of buckets ahead, a power of 2
inline constexpr int kBucketsPerStep = 32;        // the queue's buckets in a straight step's length of f
static_assert(std::has_single_bit(kQueueSlots));

// The queue's storage, kept between searches.
struct QueueStorage {
  std::vector<std::vector<QueueEntry>> slots;            // the ring, kQueueSlots buckets once used
  std::array<std::uint64_t, kQueueSlots / 64> filled{};  // bit k set when slot k holds entries
  std::vector<QueueEntry> current;                       // the bucket taken from, sorted
  std::vector<QueueEntry> ahead;                         // entries beyond the ring, in the order queued
};

// A* on the 8-connected padded grid with the octile heuristic and no corner cutting, in tiles allocated when
// first reached and kept between searches: a stamp marks what belongs to the current one, so nothing is
// cleared.
class GridSearch {
 public:
  GridSearch() = default;
  explicit GridSearch(const StaticPlanes& planes);

  // One search from padded cell start to goal avoiding cells with any of `avoid` set; true when the goal
  // was expanded. Adds the cells expanded to `expanded`.
  bool run(std::int32_t start, std::int32_t goal, std::uint32_t avoid, const TileSources& sources,
           std::int64_t& expanded);
  // After a run that found the goal: the cells from the goal back to the start, and the goal's cost
  // [m-equivalent].
  const std::vector<std::int32_t>& trace(std::int32_t start, std::int32_t goal);
  double cost_of(std::int32_t goal) const;
  // Whether the last search expanded a cell of padded columns [x0, x1] and rows [y0, y1] (clipped to the
  // grid): only those cells' neighbours had their state and cost read.
  bool expanded_within(int x0, int y0, int x1, int y1) const;

  Tiles& tiles() { return tiles_; }
  const Tiles& tiles() const { return tiles_; }
  std::size_t bytes() const;  // [B]

 private:
  // The tile holding padded cell (x, y), allocated and filled when first needed.
  Tile& tile_at(int x, int y, const TileSources& sources) {
    Tile* t = tiles_.find(x >> kTileShift, y >> kTileShift);
    return t != nullptr ? *t : add_tile(x >> kTileShift, y >> kTileShift, sources);
  }
  Tile& add_tile(int tx, int ty, const TileSources& sources);
  void next_stamp();

  int stride_ = 0;
  std::array<std::int32_t, 8> offsets_{};  // +x, -x, +y, -y, then the diagonals +x+y, -x+y, +x-y, -x-y
  Tiles tiles_;
  QueueStorage queue_;
  // straight_runs_[n] and diagonal_runs_[n] the length of n straight or diagonal moves [m], as the
  // heuristic sums them.
  std::vector<double> straight_runs_;
  std::vector<double> diagonal_runs_;
  std::vector<std::int32_t> trace_;
  std::uint32_t stamp_ = 0;  // this search reaches cells with stamp_ and expands them with stamp_ + 1
};

}  // namespace groundhog::planning::detail
