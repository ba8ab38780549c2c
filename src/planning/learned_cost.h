#pragma once

// The learned cost: one hour layer of the conditioning memory, stamped on the planning grid; private to the
// planning module.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <groundhog/conditioning/cost_map.h>
#include <groundhog/planning/grid_planner.h>

#include "search_tiles.h"
#include "static_planes.h"

namespace groundhog::planning::detail {

// One rectangle of planning cells a conditioning cell, indexed by the search tiles it reaches, so that a
// new tile finds its stamps without a scan and memory grows with the cells the memory holds, not the map.
class LearnedCost {
 public:
  // What one conditioning cell stamps: a rectangle of planning cells.
  struct Stamp {
    std::int32_t x0, x1, y0, y1;  // padded columns and rows, inclusive
    float extra;                  // v_weight * V / lambda_present; where stamps overlap, the highest counts
    bool forbid;                  // V >= forbid_above
  };
  static_assert(sizeof(Stamp) == 24, "docs/planning.md gives a stamp's size");

  // Replaces the stamps with those of one layer's cells of V > 0 (V normalised by lambda_present), and
  // copies them into the tiles there are.
  void set(const conditioning::CostMap& map, double lambda_present, const PlannerConfig& config,
           double robot_radius, const StaticPlanes& planes, Tiles& tiles);
  // Takes the stamps out, of the tiles too.
  void clear(Tiles& tiles);

  const std::vector<Stamp>& stamps() const { return stamps_; }
  // Whether any stamp forbids its cells.
  bool forbids() const { return forbidding_ != 0; }
  // Whether cell (i, j) is forbidden, and its extra cost factor.
  bool forbidden(int i, int j) const;
  float extra(int i, int j) const;
  // Copies the stamps reaching the tile of padded cells [x0, x1) x [y0, y1), just added, into it.
  void stamp(Tile& tile, int x0, int y0, int x1, int y1) const;

  std::size_t bytes() const;  // [B]

 private:
  // f(stamp) for each stamp reaching the tile of padded cell (x, y).
  template <typename F>
  void for_each_stamp_at(int x, int y, F&& f) const;
  // Adds a stamp of the planning cells [i0, i1] x [j0, j1], if there are any.
  void add(int i0, int i1, int j0, int j1, float extra, bool forbid);
  // Indexes stamps_ by the tiles they reach.
  void index(const Tiles& tiles);
  // Copies the stamps into the tiles there are (set), or takes them out.
  void apply(Tiles& tiles, bool set) const;

  std::vector<Stamp> stamps_;               // one a conditioning cell
  std::vector<std::int32_t> tile_stamps_;   // stamps_ indices reaching each tile, tile by tile
  std::vector<std::int32_t> tile_first_;    // where each tile's run of tile_stamps_ starts; one more
  int tile_columns_ = 0;                    // of the tiles indexed
  std::int64_t forbidding_ = 0;             // stamps that forbid
  std::vector<std::int32_t> column_cells_;  // set()'s conditioning column of each planning column, reused
  std::vector<std::int32_t> row_cells_;     // and row of each row
};

}  // namespace groundhog::planning::detail
