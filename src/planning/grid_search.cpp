#include "grid_search.h"

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <numbers>
#include <type_traits>
#include <utility>

namespace groundhog::planning::detail {
namespace {

// A radix heap (Ahuja, Mehlhorn, Orlin and Tarjan, 1990) on the bits of f. With a consistent heuristic A*
// takes f values out in non-decreasing order, which is all a radix heap needs; a push is O(1) and a pop
// moves entries down a few buckets, without the unpredictable branches of a binary heap's sift-down.
// Bucket b holds keys whose highest bit differing from `last_` is bit b - 1; bucket 0 holds keys equal to
// it, taken last in, first out. It lives on the stack of one search, over the search's reused buckets, so
// that the compiler can keep its counters in registers.
class RadixQueue {
 public:
  explicit RadixQueue(std::array<std::vector<QueueEntry>, kQueueBuckets>& buckets) : buckets_(buckets) {
    for (std::vector<QueueEntry>& bucket : buckets_) bucket.clear();
  }

  void push(QueueEntry entry) {
    // f can come out one rounding error below the f just taken out, where exact arithmetic would give it
    // equal: it is queued as equal, which cannot change the search beyond that rounding error.
    entry.key = std::max(entry.key, last_);
    const int b = bucket_of(entry.key);
    buckets_[b].push_back(entry);
    note(b, entry.key);
  }

  // Takes out an entry of the smallest key into `out`; false when the queue is empty. Entries that
  // stale(entry) says are useless (their cell is expanded already) are dropped when met while refilling
  // bucket 0, rather than moved down again and taken out later.
  template <typename Stale>
  bool pop(QueueEntry& out, const Stale& stale) {
    while ((filled_ & 1) == 0) {
      if (filled_ == 0) return false;
      // Refill bucket 0: the lowest filled bucket's smallest key becomes last_, and its entries all move
      // to lower buckets, those equal to it to bucket 0.
      const int b = std::countr_zero(filled_);
      std::vector<QueueEntry>& from = buckets_[b];
      last_ = smallest_[b];
      filled_ &= ~(std::uint64_t{1} << b);
      for (const QueueEntry& e : from) {
        if (stale(e)) continue;
        const int to = bucket_of(e.key);
        buckets_[to].push_back(e);
        note(to, e.key);
      }
      from.clear();
    }
    std::vector<QueueEntry>& first = buckets_[0];
    out = first.back();
    first.pop_back();
    if (first.empty()) filled_ &= ~std::uint64_t{1};
    return true;
  }

 private:
  int bucket_of(std::uint64_t key) const { return 64 - std::countl_zero(key ^ last_); }  // 0 when equal
  // Bucket b has received a key: it is filled, and its smallest key is known without a scan.
  void note(int b, std::uint64_t key) {
    const std::uint64_t bit = std::uint64_t{1} << b;
    smallest_[b] = (filled_ & bit) == 0 || key < smallest_[b] ? key : smallest_[b];
    filled_ |= bit;
  }

  std::array<std::vector<QueueEntry>, kQueueBuckets>& buckets_;
  std::array<std::uint64_t, kQueueBuckets> smallest_{};  // the smallest key of each filled bucket
  std::uint64_t filled_ = 0;                             // bit b set when bucket b holds entries
  std::uint64_t last_ = 0;                               // the key taken out last
};

}  // namespace

GridSearch::GridSearch(const StaticPlanes& planes)
    : stride_(planes.stride()),
      offsets_{1, -1, stride_, -stride_, stride_ + 1, stride_ - 1, -stride_ + 1, -stride_ - 1},
      tiles_((stride_ + kTileSide - 1) / kTileSide, (planes.height() + 2 + kTileSide - 1) / kTileSide) {}

Tile& GridSearch::add_tile(int tx, int ty, const TileSources& sources) {
  Tile& tile = tiles_.add(tx, ty);
  const int x0 = tx * kTileSide;
  const int y0 = ty * kTileSide;
  const int x1 = std::min(x0 + kTileSide, stride_);
  const int y1 = std::min(y0 + kTileSide, sources.planes.height() + 2);
  tile.state.fill(kBlockedStatic);  // the part beyond the padded grid, never reached
  tile.learned.fill(0.0f);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      // The search needs no more than blocked or not.
      tile.state[static_cast<std::size_t>(((y - y0) << kTileShift) | (x - x0))] =
          sources.planes.blocked(static_cast<std::int64_t>(y) * stride_ + x) ? kBlockedStatic : 0;
    }
  }
  sources.learned.stamp(tile, x0, y0, x1, y1);
  sources.bumps.stamp(tile, stride_, x0, y0, x1, y1);
  return tile;
}

void GridSearch::next_stamp() {
  // Each search uses two stamps: reached, and expanded. Before they outgrow their bits, every cell's stamp
  // is reset once.
  constexpr std::uint32_t kMaxStamp = (std::uint32_t{1} << (32 - kStampShift)) - 1;
  if (stamp_ + 3 > kMaxStamp) {
    tiles_.for_each([](int, int, Tile& tile) {
      for (std::uint32_t& state : tile.state) state &= (std::uint32_t{1} << kStampShift) - 1;
    });
    stamp_ = 0;
  }
  stamp_ += 2;
}

bool GridSearch::run(std::int32_t start, std::int32_t goal, std::uint32_t avoid, const TileSources& sources,
                     std::int64_t& expanded) {
  next_stamp();
  const std::uint32_t reached = stamp_;
  const std::uint32_t closed = stamp_ + 1;
  const double straight = sources.planes.resolution();
  const double diagonal = straight * std::numbers::sqrt2;
  const int stride = stride_;
  const int goal_x = goal % stride;
  const int goal_y = goal / stride;
  // Octile distance [m]: exact on an empty grid, so admissible and consistent when costs are >= length.
  const auto heuristic = [=](int x, int y) {
    const int dx = std::abs(x - goal_x);
    const int dy = std::abs(y - goal_y);
    const int lo = std::min(dx, dy);
    return straight * (dx + dy - 2 * lo) + diagonal * lo;
  };
  static constexpr std::array<int, 8> kDx = {1, -1, 0, 0, 1, -1, 1, -1};
  static constexpr std::array<int, 8> kDy = {0, 0, 1, -1, 1, 1, -1, -1};
  // The same moves within a tile.
  static constexpr std::array<int, 8> kLocal = {
      1, -1, kTileSide, -kTileSide, kTileSide + 1, kTileSide - 1, -kTileSide + 1, -kTileSide - 1};
  constexpr std::uint32_t kKeepBelowStamp = (std::uint32_t{1} << kStampShift) - 1;

  RadixQueue queue(buckets_);
  const int start_x = start % stride;
  const int start_y = start / stride;
  {
    Tile& t = tile_at(start_x, start_y, sources);
    const int l = tile_local(start_x, start_y);
    t.g[l] = 0.0;
    t.state[l] = (t.state[l] & kFlagMask) | (reached << kStampShift);
  }
  queue.push({std::bit_cast<std::uint64_t>(heuristic(start_x, start_y)), start_x, start_y});
  std::int64_t count = 0;
  bool found = false;
  // Popped entries lie in tiles that exist: they were reached.
  const auto expanded_already = [&](const QueueEntry& e) {
    return (tiles_.find(e.x >> kTileShift, e.y >> kTileShift)->state[tile_local(e.x, e.y)] >> kStampShift) ==
           closed;
  };
  QueueEntry top{};
  while (queue.pop(top, expanded_already)) {
    Tile& tile = *tiles_.find(top.x >> kTileShift, top.y >> kTileShift);
    const int cell = tile_local(top.x, top.y);
    const std::uint32_t state = tile.state[cell];
    if ((state >> kStampShift) == closed) continue;  // a stale entry: the cell was expanded at a lower cost
    tile.state[cell] = (state & kKeepBelowStamp) | (closed << kStampShift);
    ++count;
    if (top.x == goal_x && top.y == goal_y) {
      found = true;
      break;
    }
    const double g = tile.g[cell];
    // Expands the cell, with neighbour(k) giving the tile and local index of move k's cell.
    const auto expand = [&](const auto& neighbour) {
      // Relaxes the move k (a compile-time constant, so that its step and direction fold away).
      const auto relax = [&]<int k>(std::integral_constant<int, k>) {
        const auto [t, next] = neighbour(k);
        const std::uint32_t s = t->state[next];
        const std::uint32_t stamp = s >> kStampShift;
        if (stamp == closed) return;
        const double step = k < 4 ? straight : diagonal;
        const double next_g = g + step * (1.0 + static_cast<double>(t->learned[next]));
        if (stamp == reached && next_g >= t->g[next]) return;
        t->g[next] = next_g;
        t->state[next] =
            (s & kFlagMask) | (static_cast<std::uint32_t>(k) << kDirectionShift) | (reached << kStampShift);
        const int x = top.x + kDx[k];
        const int y = top.y + kDy[k];
        queue.push({std::bit_cast<std::uint64_t>(next_g + heuristic(x, y)), x, y});
      };
      const auto open = [&](int k) {
        const auto [t, next] = neighbour(k);
        return (t->state[next] & avoid) == 0;
      };
      // A diagonal move needs the two orthogonal cells beside it open.
      const bool px = open(0);
      const bool mx = open(1);
      const bool py = open(2);
      const bool my = open(3);
      if (px) relax(std::integral_constant<int, 0>{});
      if (mx) relax(std::integral_constant<int, 1>{});
      if (py) relax(std::integral_constant<int, 2>{});
      if (my) relax(std::integral_constant<int, 3>{});
      if (px && py && open(4)) relax(std::integral_constant<int, 4>{});
      if (mx && py && open(5)) relax(std::integral_constant<int, 5>{});
      if (px && my && open(6)) relax(std::integral_constant<int, 6>{});
      if (mx && my && open(7)) relax(std::integral_constant<int, 7>{});
    };
    const int lx = top.x & kTileMask;
    const int ly = top.y & kTileMask;
    if (lx > 0 && lx < kTileMask && ly > 0 && ly < kTileMask) {
      // All eight neighbours in the same tile: the common case.
      expand([&](int k) { return std::pair<Tile*, int>(&tile, cell + kLocal[k]); });
    } else {
      expand([&](int k) {
        const int x = top.x + kDx[k];
        const int y = top.y + kDy[k];
        return std::pair<Tile*, int>(&tile_at(x, y, sources), tile_local(x, y));
      });
    }
  }
  expanded += count;
  return found;
}

const std::vector<std::int32_t>& GridSearch::trace(std::int32_t start, std::int32_t goal) {
  // The goal and every cell traced back from it were reached by the search: their tiles exist.
  trace_.clear();
  for (std::int32_t cell = goal;;) {
    trace_.push_back(cell);
    if (cell == start) break;
    const int x = cell % stride_;
    const int y = cell / stride_;
    const std::uint32_t state = tiles_.find_cell(x, y)->state[static_cast<std::size_t>(tile_local(x, y))];
    cell -= offsets_[(state >> kDirectionShift) & 7];
  }
  return trace_;
}

double GridSearch::cost_of(std::int32_t goal) const {
  const int x = goal % stride_;
  const int y = goal / stride_;
  return tiles_.find_cell(x, y)->g[static_cast<std::size_t>(tile_local(x, y))];
}

bool GridSearch::expanded_within(int x0, int y0, int x1, int y1) const {
  const std::uint32_t closed = stamp_ + 1;
  const int rows = static_cast<int>(tiles_.rows()) * kTileSide;
  for (int y = std::max(y0, 0); y <= std::min(y1, rows - 1); ++y) {
    for (int x = std::max(x0, 0); x <= std::min(x1, stride_ - 1); ++x) {
      const Tile* tile = tiles_.find_cell(x, y);
      if (tile != nullptr &&
          (tile->state[static_cast<std::size_t>(tile_local(x, y))] >> kStampShift) == closed)
        return true;
    }
  }
  return false;
}

std::size_t GridSearch::bytes() const {
  std::size_t bytes = trace_.capacity() * sizeof(std::int32_t) + tiles_.bytes();
  for (const std::vector<QueueEntry>& bucket : buckets_) bytes += bucket.capacity() * sizeof(QueueEntry);
  return bytes;
}

}  // namespace groundhog::planning::detail
