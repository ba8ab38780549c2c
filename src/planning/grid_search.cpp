#include "grid_search.h"

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <numbers>
#include <type_traits>
#include <utility>

namespace groundhog::planning::detail {
namespace {

// The moves in the order of GridSearch::offsets_, as steps in x and y.
constexpr std::array<int, 8> kDx = {1, -1, 0, 0, 1, -1, 1, -1};
constexpr std::array<int, 8> kDy = {0, 0, 1, -1, 1, 1, -1, -1};

// A bucket queue on f. Bucket i holds the keys f with floor(f / width) = i; the buckets ahead of the one
// taken from lie in a ring of kQueueSlots slots, and keys beyond the ring are kept aside until it reaches
// them. With a consistent heuristic A* takes f out in non-decreasing order, so an entry is queued into its
// bucket and moved once more, when the bucket comes to be taken from and is sorted: the smallest f first
// and, of equal f, the entry queued last (the order BreaksTiesAsTheReferenceOrder pins). Unlike a radix
// heap's, an entry is not moved again each time the smallest key changes. It lives on the stack of one
// search, over the search's reused storage, so that the compiler can keep its counters in registers.
class BucketQueue {
 public:
  // A queue holding `first` alone, with buckets of `width` [m-equivalent].
  BucketQueue(QueueStorage& storage, double width, QueueEntry first)
      : s_(storage), scale_(1.0 / width), last_(first.key), current_index_(index_of(first.key)) {
    // Only slots marked filled hold entries, those a search that ended at its goal left behind.
    s_.slots.resize(kQueueSlots);
    for (std::size_t word = 0; word < s_.filled.size(); ++word) {
      for (std::uint64_t bits = s_.filled[word]; bits != 0; bits &= bits - 1)
        s_.slots[(word << 6) | static_cast<std::size_t>(std::countr_zero(bits))].clear();
    }
    s_.filled.fill(0);
    s_.current.assign(1, first);
    s_.ahead.clear();
  }

  // Queues `count` entries, in their order.
  [[gnu::noinline]] void push(const QueueEntry* entries, int count) {
    for (int i = 0; i < count; ++i) push(entries[i]);
  }

  void push(QueueEntry entry) {
    // f can come out one rounding error below the f just taken out, where exact arithmetic would give it
    // equal: it is queued as equal, which cannot change the search beyond that rounding error.
    entry.key = std::max(entry.key, last_);
    const std::int64_t index = index_of(entry.key);
    if (index == current_index_) {
      insert_current(entry);
    } else if (in_ring(index)) {
      add_to_slot(index, entry);
    } else {
      ahead_index_ = s_.ahead.empty() ? index : std::min(ahead_index_, index);
      s_.ahead.push_back(entry);
    }
  }

  // Takes out an entry of the smallest key into `out`; false when the queue is empty. Entries that
  // stale(entry) says are useless (their cell is expanded already) are dropped when their bucket comes to
  // be taken from.
  template <typename Stale>
  bool pop(QueueEntry& out, const Stale& stale) {
    std::vector<QueueEntry>& current = s_.current;
    while (current.empty()) {
      if (!next_bucket(stale)) return false;
    }
    out = current.back();
    current.pop_back();
    last_ = out.key;
    return true;
  }

 private:
  static constexpr std::size_t kSlotMask = kQueueSlots - 1;
  static constexpr std::size_t kInsertionSortMax = 32;

  // Non-decreasing in the key, as the order needs; keys past 2^62 buckets share the last, still in order.
  std::int64_t index_of(std::uint64_t key) const {
    return static_cast<std::int64_t>(std::min(std::bit_cast<double>(key) * scale_, 0x1p62));
  }

  // Whether bucket `index`, at or after the one taken from, lies in the ring.
  bool in_ring(std::int64_t index) const {
    return index - current_index_ < static_cast<std::int64_t>(kQueueSlots);
  }

  void add_to_slot(std::int64_t index, const QueueEntry& entry) {
    const auto slot = static_cast<std::size_t>(index) & kSlotMask;
    s_.slots[slot].push_back(entry);
    s_.filled[slot >> 6] |= std::uint64_t{1} << (slot & 63);
  }

  // The bucket taken from is kept sorted by key, descending, entries of equal key in the order queued, so
  // that its back is the next to take out.
  void insert_current(const QueueEntry& entry) {
    std::vector<QueueEntry>& current = s_.current;
    if (current.empty() || entry.key <= current.back().key) {
      current.push_back(entry);
      return;
    }
    // After the entries of larger or equal key.
    const auto at = std::partition_point(current.begin(), current.end(),
                                         [&](const QueueEntry& e) { return e.key >= entry.key; });
    current.insert(at, entry);
  }

  // Sorts entries given newest first by key, descending, those of equal key oldest first: the back is then
  // the smallest key queued last. Keys are mostly queued in rising order, so few entries move.
  static void sort_descending(std::vector<QueueEntry>& entries) {
    if (entries.size() > kInsertionSortMax) {
      std::reverse(entries.begin(), entries.end());
      std::stable_sort(entries.begin(), entries.end(),
                       [](const QueueEntry& a, const QueueEntry& b) { return a.key > b.key; });
      return;
    }
    for (auto it = entries.begin() + (entries.empty() ? 0 : 1); it != entries.end(); ++it) {
      const QueueEntry e = *it;
      auto at = it;
      for (; at != entries.begin() && (at - 1)->key <= e.key; --at) *at = *(at - 1);
      *at = e;
    }
  }

  // Moves to the next filled bucket, sorted into s_.current; false when there is none.
  template <typename Stale>
  bool next_bucket(const Stale& stale) {
    std::int64_t next = next_filled();
    if (next < 0) {
      if (s_.ahead.empty()) return false;
      next = ahead_index_;
    }
    current_index_ = next;
    if (!s_.ahead.empty() && in_ring(ahead_index_)) bring_in_ahead();
    const auto slot = static_cast<std::size_t>(current_index_) & kSlotMask;
    s_.filled[slot >> 6] &= ~(std::uint64_t{1} << (slot & 63));
    std::vector<QueueEntry>& from = s_.slots[slot];
    std::vector<QueueEntry>& current = s_.current;
    for (auto e = from.rbegin(); e != from.rend(); ++e) {
      if (!stale(*e)) current.push_back(*e);
    }
    from.clear();
    sort_descending(current);
    return true;
  }

  // The index of the first filled slot after the current bucket's, or -1 when every slot is empty.
  std::int64_t next_filled() const {
    const std::size_t from = (static_cast<std::size_t>(current_index_) + 1) & kSlotMask;
    std::size_t word = from >> 6;
    std::uint64_t bits = s_.filled[word] & (~std::uint64_t{0} << (from & 63));
    for (std::size_t n = 0; n <= kQueueSlots / 64; ++n) {
      if (bits != 0) {
        const std::size_t slot = (word << 6) | static_cast<std::size_t>(std::countr_zero(bits));
        return current_index_ + 1 + static_cast<std::int64_t>((slot - from) & kSlotMask);
      }
      word = (word + 1) % s_.filled.size();
      bits = s_.filled[word];
    }
    return -1;
  }

  // The ring has moved on: the entries kept aside that now fall within it go to their slots, in the order
  // they were queued. No entry was queued there yet, since the ring did not reach those buckets.
  void bring_in_ahead() {
    std::vector<QueueEntry>& ahead = s_.ahead;
    std::size_t kept = 0;
    std::int64_t lowest = 0;
    for (const QueueEntry& e : ahead) {
      const std::int64_t index = index_of(e.key);
      if (in_ring(index)) {
        add_to_slot(index, e);
      } else {
        lowest = kept == 0 ? index : std::min(lowest, index);
        ahead[kept++] = e;
      }
    }
    ahead.resize(kept);
    ahead_index_ = lowest;
  }

  QueueStorage& s_;
  double scale_;                  // 1 / the buckets' width [1/m-equivalent]
  std::uint64_t last_;            // the key taken out last
  std::int64_t current_index_;    // the bucket taken from
  std::int64_t ahead_index_ = 0;  // the lowest bucket of the entries kept aside, when there are any
};

}  // namespace

GridSearch::GridSearch(const StaticPlanes& planes)
    : stride_(planes.stride()),
      offsets_{1, -1, stride_, -stride_, stride_ + 1, stride_ - 1, -stride_ + 1, -stride_ - 1},
      tiles_((stride_ + kTileSide - 1) / kTileSide, (planes.height() + 2 + kTileSide - 1) / kTileSide) {
  const double straight = planes.resolution();
  const double diagonal = straight * std::numbers::sqrt2;
  const auto n = static_cast<std::size_t>(std::max(stride_, planes.height() + 2));
  straight_runs_.resize(n);
  diagonal_runs_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    straight_runs_[k] = straight * static_cast<double>(k);
    diagonal_runs_[k] = diagonal * static_cast<double>(k);
  }
}

Tile& GridSearch::add_tile(int tx, int ty, const TileSources& sources) {
  Tile& tile = tiles_.add(tx, ty);
  const int x0 = tx * kTileSide;
  const int y0 = ty * kTileSide;
  const int x1 = std::min(x0 + kTileSide, stride_);
  const int y1 = std::min(y0 + kTileSide, sources.planes.height() + 2);
  tile.cell.fill({kBlockedStatic, 0.0f});  // the part beyond the padded grid, never reached
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      // The search needs no more than blocked or not.
      tile.cell[static_cast<std::size_t>(((y - y0) << kTileShift) | (x - x0))].state =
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
      for (TileCell& c : tile.cell) c.state &= kBelowStamp;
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
  const double* const straight_run = straight_runs_.data();
  const double* const diagonal_run = diagonal_runs_.data();
  const auto heuristic = [=](int x, int y) {
    const int dx = std::abs(x - goal_x);
    const int dy = std::abs(y - goal_y);
    const int lo = std::min(dx, dy);
    return straight_run[dx + dy - 2 * lo] + diagonal_run[lo];
  };
  // The same moves within a tile.
  static constexpr std::array<int, 8> kLocal = {
      1, -1, kTileSide, -kTileSide, kTileSide + 1, kTileSide - 1, -kTileSide + 1, -kTileSide - 1};
  // No cell holds a stamp above `closed`: a state at or above closed_state is expanded, and one at or above
  // reached_state that is not expanded is reached.
  const std::uint32_t closed_state = closed << kStampShift;
  const std::uint32_t reached_state = reached << kStampShift;

  const int start_x = start % stride;
  const int start_y = start / stride;
  {
    Tile& t = tile_at(start_x, start_y, sources);
    const int l = tile_local(start_x, start_y);
    t.g[l] = 0.0;
    t.cell[l].state = (t.cell[l].state & kFlagMask) | reached_state;
  }
  BucketQueue queue(queue_, straight / kBucketsPerStep,
                    {std::bit_cast<std::uint64_t>(heuristic(start_x, start_y)), start_x, start_y});
  std::int64_t count = 0;
  bool found = false;
  // Popped entries lie in tiles that exist: they were reached.
  const auto expanded_already = [&](const QueueEntry& e) {
    return tiles_.find(e.x >> kTileShift, e.y >> kTileShift)->cell[tile_local(e.x, e.y)].state >=
           closed_state;
  };
  QueueEntry top{};
  while (queue.pop(top, expanded_already)) {
    Tile& tile = *tiles_.find(top.x >> kTileShift, top.y >> kTileShift);
    const int cell = tile_local(top.x, top.y);
    const std::uint32_t state = tile.cell[cell].state;
    if (state >= closed_state) continue;  // a stale entry: the cell was expanded at a lower cost
    tile.cell[cell].state = (state & kBelowStamp) | closed_state;
    ++count;
    if (top.x == goal_x && top.y == goal_y) {
      found = true;
      break;
    }
    const double g = tile.g[cell];
    // The cells this expansion reaches or reaches more cheaply, queued together after it in the order
    // reached: one call into the queue an expansion, so the loop keeps its registers.
    std::array<QueueEntry, 8> reached_now;
    int reached_count = 0;
    // Expands the cell, with neighbour(k) giving the tile and local index of move k's cell.
    const auto expand = [&](const auto& neighbour) {
      // Relaxes the move k (a compile-time constant, so that its step and direction fold away).
      const auto relax = [&]<int k>(std::integral_constant<int, k>) {
        const auto [t, next] = neighbour(k);
        const std::uint32_t s = t->cell[next].state;
        if (s >= closed_state) return;
        const double step = k < 4 ? straight : diagonal;
        const double next_g = g + step * (1.0 + static_cast<double>(t->cell[next].learned));
        if (s >= reached_state && next_g >= t->g[next]) return;
        t->g[next] = next_g;
        t->cell[next].state =
            (s & kFlagMask) | (static_cast<std::uint32_t>(k) << kDirectionShift) | reached_state;
        const int x = top.x + kDx[k];
        const int y = top.y + kDy[k];
        reached_now[reached_count++] = {std::bit_cast<std::uint64_t>(next_g + heuristic(x, y)), x, y};
      };
      const auto open = [&](int k) {
        const auto [t, next] = neighbour(k);
        return (t->cell[next].state & avoid) == 0;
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
    queue.push(reached_now.data(), reached_count);
  }
  expanded += count;
  return found;
}

const std::vector<std::int32_t>& GridSearch::trace(std::int32_t start, std::int32_t goal) {
  // The goal and every cell traced back from it were reached by the search: their tiles exist. The walk
  // keeps x and y, so that no cell's index is divided.
  trace_.clear();
  int x = goal % stride_;
  int y = goal / stride_;
  for (std::int32_t cell = goal;;) {
    trace_.push_back(cell);
    if (cell == start) break;
    const std::uint32_t state =
        tiles_.find_cell(x, y)->cell[static_cast<std::size_t>(tile_local(x, y))].state;
    const auto k = static_cast<std::size_t>((state >> kDirectionShift) & 7);
    x -= kDx[k];
    y -= kDy[k];
    cell -= offsets_[k];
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
          (tile->cell[static_cast<std::size_t>(tile_local(x, y))].state >> kStampShift) == closed)
        return true;
    }
  }
  return false;
}

std::size_t GridSearch::bytes() const {
  std::size_t bytes = trace_.capacity() * sizeof(std::int32_t) + tiles_.bytes() +
                      (straight_runs_.capacity() + diagonal_runs_.capacity()) * sizeof(double);
  for (const std::vector<QueueEntry>& slot : queue_.slots) bytes += slot.capacity() * sizeof(QueueEntry);
  bytes += queue_.slots.capacity() * sizeof(std::vector<QueueEntry>) +
           (queue_.current.capacity() + queue_.ahead.capacity()) * sizeof(QueueEntry);
  return bytes;
}

}  // namespace groundhog::planning::detail
