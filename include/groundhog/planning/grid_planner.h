#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <groundhog/conditioning/memory.h>
#include <groundhog/core/occupancy_grid.h>
#include <groundhog/planning/world_raster.h>
#include <groundhog/sim/world_config.h>

namespace groundhog::planning {
namespace detail {
struct WorldRaster;
}  // namespace detail

/// The path planner's settings (docs/planning.md).
struct PlannerConfig {
  double resolution = 0.1;  ///< planning cell size [m], finer than the 0.4 m conditioning grid
  /// Kept clear beyond the robot's radius [m] (nav2's inscribed radius + margin).
  double inflation_margin = 0.05;
  /// Extra cost of a move per unit of V/100 of the conditioning cell it enters, as a multiple of the move's
  /// length: a cell of V = 100 costs (1 + v_weight) times its length.
  double v_weight = 4.0;
  /// Cells of V at or above this are forbidden unless no path exists without them; > 100 disables it.
  double forbid_above = 101.0;
  /// Radius of the temporary obstacle a bump or a wheel drop leaves where it happened, for the rest of the
  /// errand [m] (what a navigation stack's bumper and cliff layers do); 0, the thesis's planner, leaves it
  /// out.
  double bump_radius = 0.0;
  /// Spread each conditioning cell's learned cost over the planning cells within the robot's radius of it,
  /// so that the robot's body, not only its centre, keeps out of a cell it learned to avoid. Off, the
  /// thesis's rule: a cell's V costs a path whose centre enters it.
  bool spread_learned = false;
};

/// The first thing wrong with the settings ("resolution must be > 0"), or "" when they are sound.
std::string find_problem(const PlannerConfig& config);

/// What a planning request came to. Expected outcomes, not errors.
enum class PlanStatus {
  kOk,                  ///< a path, avoiding forbidden cells and temporary obstacles
  kOkThroughForbidden,  ///< a path, but only through forbidden cells or temporary obstacles
  kStartBlocked,        ///< the start is inside an obstacle or its inflation (and no free cell is near)
  kGoalBlocked,         ///< the goal is
  kNoPath,              ///< start and goal are not connected
};

/// "ok", "ok_through_forbidden", "start_blocked", "goal_blocked", "no_path".
const char* plan_status_name(PlanStatus status);

struct PlanResult {
  PlanStatus status = PlanStatus::kNoPath;
  /// The exact start, the cell centres from the start cell to the goal cell, and the exact goal [m]
  /// (consecutive duplicates left out). Empty unless ok().
  std::vector<Eigen::Vector2d> path;
  double cost = 0.0;          ///< the cost of the cell moves, start cell to goal cell [m-equivalent]
  double length = 0.0;        ///< the length of `path` as a polyline [m]
  std::int64_t expanded = 0;  ///< nodes expanded, over both searches when there were two, for benchmarks
  bool ok() const { return status == PlanStatus::kOk || status == PlanStatus::kOkThroughForbidden; }
};

/// A* on an 8-connected grid with the octile heuristic and no corner cutting (a diagonal move needs both
/// cells beside it free), optimal for its costs: moving into a cell costs the move's length (resolution or
/// resolution * sqrt 2 [m]) times (1 + v_weight * V / 100) of the conditioning cell holding that cell's
/// centre. Static obstacles come from an occupancy grid inflated by the robot's radius plus a margin; the
/// learned cost comes from one hour layer of the conditioning memory. Memory grows with what is used, not
/// with the map: the static obstacles are bit planes, the learned cost is one rectangle a conditioning
/// cell, and the search works in square tiles allocated when a search first reaches them and kept between
/// plans (a stamp marks what belongs to the current one, so nothing is cleared); see
/// docs/planning.md.
class GridPlanner {
 public:
  /// Builds the planning grid over the map's extent at the configured resolution; a planning cell is
  /// blocked when any map cell it covers is not free, when it reaches beyond the map, or when its centre
  /// lies closer than robot_radius + inflation_margin [m] to a map cell that is not free or to the map's
  /// edge. robot_radius >= 0 [m]; the config must pass find_problem.
  GridPlanner(const OccupancyGrid& map, double robot_radius, const PlannerConfig& config = {});
  /// The same planner as GridPlanner(rasterize_static_world(world, bounds, config.resolution), ...), built
  /// band by band so that the whole raster is never held.
  GridPlanner(const sim::WorldConfig& world, const Eigen::AlignedBox2d& bounds, double robot_radius,
              const PlannerConfig& config = {});

  /// Sets the learned cost from one layer of the memory (cells with no V cost nothing extra), replacing
  /// the previous one; cells of V >= forbid_above become forbidden.
  void set_learned_cost(const conditioning::Memory& memory, int layer);
  /// Clears the learned cost and the forbidden cells.
  void clear_learned_cost();

  /// Marks a short-lived obstacle, such as what a bumper just hit: planning cells within `radius` [m] of it
  /// plus the inflation radius are avoided, like forbidden cells, unless no path exists without them. The
  /// learned cost is untouched: this is what the robot knows now, not what it has learned.
  void add_temporary_obstacle(const Eigen::Vector2d& p_W, double radius);
  void clear_temporary_obstacles();

  /// Plans from start to goal [m], world frame. A start that lies in the inflation of an obstacle but not
  /// in the obstacle (the robot was pushed against a wall) is moved to the nearest free cell centre within
  /// the inflation radius; the path then still begins at the exact start.
  PlanResult plan(const Eigen::Vector2d& start, const Eigen::Vector2d& goal);

  const PlannerConfig& config() const { return config_; }
  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return config_.resolution; }
  const Eigen::Vector2d& origin() const { return origin_; }
  /// robot_radius + inflation_margin [m].
  double inflation_radius() const { return inflation_radius_; }
  /// Whether a cell is statically blocked (obstacle or inflation); cells one beyond the grid count as
  /// blocked.
  bool blocked(int i, int j) const { return bit(blocked_bits_, index(i, j)); }
  /// Whether a cell's V is at or above forbid_above in the learned cost.
  bool forbidden(int i, int j) const;
  /// Whether a cell is avoided unless there is no other way: forbidden, or near a temporary obstacle.
  bool avoided(int i, int j) const { return avoided(static_cast<std::int32_t>(index(i, j))); }
  /// The extra cost factor v_weight * V / 100 of a planning cell.
  float learned(int i, int j) const;
  /// Sum of the extra cost over a path's cells, to check whether V changed on it.
  double learned_along(std::span<const Eigen::Vector2d> path) const;

  /// Search tiles allocated so far (kTileSide x kTileSide cells each).
  std::size_t tile_count() const { return tiles_.count(); }
  /// Bytes held by the planner's own buffers: bit planes, learned-cost rectangles, tiles, queue [B].
  std::size_t allocated_bytes() const;
  static constexpr int kTileSide = 64;  // cells a side of a search tile

 private:
  // Each cell's state in a tile is one word: its flags (statically blocked, as both kObstacle and kInflated;
  // forbidden by the learned cost; near a temporary obstacle), the direction it was reached from, and the
  // stamp of the search that last reached it. One load then tells whether a neighbour is open, reached or
  // expanded.
  static constexpr std::uint32_t kObstacle = 1;
  static constexpr std::uint32_t kInflated = 2;
  static constexpr std::uint32_t kForbidden = 4;
  static constexpr std::uint32_t kBumped = 8;  // near a temporary obstacle
  static constexpr std::uint32_t kBlockedStatic = kObstacle | kInflated;
  static constexpr std::uint32_t kAvoided = kForbidden | kBumped;  // avoided unless there is no other way
  static constexpr std::uint32_t kFlagMask = 15;
  static constexpr int kDirectionShift = 4;  // 3 bits: index of the move that reached the cell
  static constexpr int kStampShift = 7;      // the search stamp, in the remaining 25 bits
  static constexpr int kTileShift = 6;       // log2(kTileSide)
  static constexpr int kTileCells = kTileSide * kTileSide;
  static_assert(kTileSide == 1 << kTileShift);

  // The search's cells of one tile, row-major; g [m-equivalent] is valid where the stamp is the search's.
  struct Tile {
    std::array<std::uint32_t, kTileCells> state;
    std::array<float, kTileCells> learned;
    std::array<double, kTileCells> g;
  };
  // The tiles over the padded grid: a directory of pointers, null until a tile is first needed. Copies
  // are deep; tiles never move, so pointers to them stay valid while others are added.
  class Tiles {
   public:
    Tiles() = default;
    Tiles(int columns, int rows);
    Tiles(const Tiles& other);
    Tiles& operator=(const Tiles& other);
    Tiles(Tiles&&) noexcept = default;
    Tiles& operator=(Tiles&&) noexcept = default;
    ~Tiles() = default;

    Tile* find(int tx, int ty) const { return directory_[static_cast<std::size_t>(ty) * columns_ + tx]; }
    Tile& add(int tx, int ty);
    std::size_t count() const { return pool_.size(); }
    int columns() const { return static_cast<int>(columns_); }
    int rows() const { return columns_ == 0 ? 0 : static_cast<int>(directory_.size() / columns_); }
    template <typename F>
    void for_each(F&& f) const {
      for (std::size_t k = 0; k < directory_.size(); ++k) {
        if (directory_[k] != nullptr)
          f(static_cast<int>(k % columns_), static_cast<int>(k / columns_), *directory_[k]);
      }
    }
    std::size_t directory_bytes() const { return directory_.capacity() * sizeof(Tile*); }

   private:
    std::size_t columns_ = 0;
    std::vector<Tile*> directory_;
    std::vector<std::unique_ptr<Tile>> pool_;
  };

  // What one conditioning cell of the learned cost stamps: a rectangle of planning cells.
  struct Stamp {
    std::int32_t x0, x1, y0, y1;  // padded columns and rows, inclusive
    float extra;                  // v_weight * V / 100; where stamps overlap, the highest counts
    bool forbid;                  // V >= forbid_above
  };

  struct QueueEntry {
    std::uint64_t key;  // the bits of f = g + heuristic, a double >= 0: they order as f does
    std::int32_t x;     // padded column and row of the cell
    std::int32_t y;
  };
  // The search's priority queue, a radix heap over buckets_ (grid_planner.cpp).
  class RadixQueue;
  static constexpr int kBuckets = 65;

  // Cells are indexed with a one-cell blocked border, so that neighbours never need a bounds check.
  std::int64_t index(int i, int j) const { return static_cast<std::int64_t>(j + 1) * stride_ + (i + 1); }
  static bool bit(const std::vector<std::uint64_t>& plane, std::int64_t k) {
    return ((plane[static_cast<std::size_t>(k >> 6)] >> (k & 63)) & 1) != 0;
  }
  // Fills the bit planes from a source of map rows (grid_planner.cpp), band by band; the obstacle plane
  // only when asked to.
  template <typename Rows>
  void build_static(Rows& rows, int map_width, int map_height, double map_resolution,
                    const Eigen::Vector2d& extent, bool keep_obstacles);
  // Whether a cell is covered by a map cell that is not free (or beyond the map), not only inflated.
  bool obstacle(std::int32_t cell) const;
  // Whether a cell is forbidden or near a temporary obstacle, without a tile.
  bool avoided(std::int32_t cell) const;
  // The tile holding padded cell (x, y), allocated and filled when first needed.
  Tile& tile_at(int x, int y) {
    Tile* t = tiles_.find(x >> kTileShift, y >> kTileShift);
    return t != nullptr ? *t : add_tile(x >> kTileShift, y >> kTileShift);
  }
  Tile& add_tile(int tx, int ty);
  // Sets and clears flags of a cell in its tile, if it has one.
  void update_tile_flags(std::int32_t cell, std::uint32_t set, std::uint32_t clear);
  // Copies the stamps into the tiles there are (set), or takes them out.
  void apply_stamps_to_tiles(bool set);
  // Indexes stamps_ by the tiles they reach.
  void index_stamps();
  // f(stamp) for each stamp reaching the tile of padded cell (x, y).
  template <typename F>
  void for_each_stamp_at(int x, int y, F&& f) const;
  // Adds a stamp of the planning cells [i0, i1] x [j0, j1], if there are any.
  void add_stamp(int i0, int i1, int j0, int j1, float extra, bool forbid);
  // The padded index of the cell holding a world point, or -1 when it is off the grid.
  std::int32_t cell_at(const Eigen::Vector2d& p_W) const;
  Eigen::Vector2d center_of(std::int32_t cell) const;
  // The nearest cell centre within the inflation radius of p_W that is not statically blocked, or -1.
  std::int32_t nearest_free(const Eigen::Vector2d& p_W) const;
  // One A* search avoiding cells with any of `avoid` set; true when the goal was expanded.
  bool search(std::int32_t start, std::int32_t goal, std::uint32_t avoid, std::int64_t& expanded);
  void next_stamp();
  // set_learned_cost's stamps, each memory cell's spread over the robot's radius around it.
  void stamp_spread(const conditioning::Memory& memory, int layer);

  PlannerConfig config_;
  double inflation_radius_ = 0.0;
  double robot_radius_ = 0.0;
  int width_ = 0;
  int height_ = 0;
  int stride_ = 0;  // width_ + 2
  Eigen::Vector2d origin_;
  std::vector<std::uint64_t> blocked_bits_;   // padded, a bit a cell: obstacle or inflated
  std::vector<std::uint64_t> obstacle_bits_;  // padded: covered by a map cell not free; empty with world_
  std::shared_ptr<const detail::WorldRaster> world_;  // the world, when built from it
  std::vector<Stamp> stamps_;                         // the learned cost, one a conditioning cell
  std::vector<std::int32_t> tile_stamps_;             // stamps_ indices reaching each tile, tile by tile
  std::vector<std::int32_t> tile_first_;    // where each tile's run of tile_stamps_ starts; one more
  std::int64_t forbidding_ = 0;             // stamps that forbid
  std::vector<std::int32_t> bumped_;        // sorted cells near a temporary obstacle
  std::vector<std::int32_t> column_cells_;  // set_learned_cost's conditioning column of each column, reused
  std::vector<std::int32_t> row_cells_;     // and row of each row
  std::array<std::int32_t, 8> offsets_{};   // +x, -x, +y, -y, then the diagonals +x+y, -x+y, +x-y, -x-y
  // Search buffers, reused.
  Tiles tiles_;
  std::array<std::vector<QueueEntry>, kBuckets> buckets_;
  std::vector<std::int32_t> trace_;
  std::uint32_t stamp_ = 0;  // this search reaches cells with stamp_ and expands them with stamp_ + 1
};

}  // namespace groundhog::planning
