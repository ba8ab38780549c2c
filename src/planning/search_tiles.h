#pragma once

// The search's tiles: the state of the cells a search reached, and what the layers say of them, kept
// between plans; private to the planning module.

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace groundhog::planning::detail {

inline constexpr int kTileShift = 6;  // log2 of the cells a side of a tile
inline constexpr int kTileSide = 1 << kTileShift;
inline constexpr int kTileMask = kTileSide - 1;
inline constexpr int kTileCells = kTileSide * kTileSide;

// Each cell's state in a tile is one word: its flags (statically blocked, as both kObstacle and kInflated;
// forbidden by the learned cost; near a temporary obstacle), the direction it was reached from, and the
// stamp of the search that last reached it. One load then tells whether a neighbour is open, reached or
// expanded.
inline constexpr std::uint32_t kObstacle = 1;
inline constexpr std::uint32_t kInflated = 2;
inline constexpr std::uint32_t kForbidden = 4;
inline constexpr std::uint32_t kBumped = 8;  // near a temporary obstacle
inline constexpr std::uint32_t kBlockedStatic = kObstacle | kInflated;
inline constexpr std::uint32_t kAvoided = kForbidden | kBumped;  // avoided unless there is no other way
inline constexpr std::uint32_t kFlagMask = 15;
inline constexpr int kDirectionShift = 4;  // 3 bits: index of the move that reached the cell
inline constexpr int kStampShift = 7;      // the search stamp, in the remaining 25 bits
inline constexpr std::uint32_t kBelowStamp = (std::uint32_t{1} << kStampShift) - 1;  // flags and direction

// A cell's state and learned cost side by side, read together by each move: one cache line holds eight
// cells of both.
struct TileCell {
  std::uint32_t state;
  float learned;  // the learned cost's extra over the move's length [1]
};

// The search's cells of one tile, row-major; g [m-equivalent] is valid where the stamp is the search's.
struct Tile {
  std::array<TileCell, kTileCells> cell;
  std::array<double, kTileCells> g;
};

static_assert(sizeof(Tile) == 16 * kTileCells, "docs/planning.md gives a tile's size: 16 B a cell");

// The index within its tile of padded cell (x, y).
inline int tile_local(int x, int y) { return ((y & kTileMask) << kTileShift) | (x & kTileMask); }

// The tiles over the padded grid: a directory of pointers, null until a tile is first needed. Copies are
// deep; tiles never move, so pointers to them stay valid while others are added.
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
  // The tile of padded cell (x, y), or null when it has none.
  Tile* find_cell(int x, int y) const { return find(x >> kTileShift, y >> kTileShift); }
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
  // The tiles' bytes and the directory's [B].
  std::size_t bytes() const { return count() * sizeof(Tile) + directory_.capacity() * sizeof(Tile*); }

 private:
  std::size_t columns_ = 0;
  std::vector<Tile*> directory_;
  std::vector<std::unique_ptr<Tile>> pool_;
};

}  // namespace groundhog::planning::detail
