#include <algorithm>
#include <cassert>
#include <limits>
#include <utility>

#include <groundhog/conditioning/cell_table.h>

namespace groundhog::conditioning {
namespace {

constexpr int kFieldBits = 3;
// A 1 in the lowest bit of each entry's field.
constexpr std::uint64_t field_ones() {
  std::uint64_t ones = 0;
  for (int i = 0; i < kCellEntryCapacity; ++i) ones |= std::uint64_t{1} << (kFieldBits * i);
  return ones;
}
constexpr std::uint64_t kFieldOnes = field_ones();
static_assert(kEventTypeCount + 1 < (1 << kFieldBits), "a type + 1 fits a field, and 0 is no entry");
static_assert(kFieldBits * kCellEntryCapacity <= 36, "the entries fit low_ and the low half of high_");

// A 1 in the lowest bit of each field that is not 0.
std::uint64_t nonzero_fields(std::uint64_t fields) {
  return (fields | fields >> 1 | fields >> 2) & kFieldOnes;
}

// How many of nonzero_fields' flags are set, without a popcount instruction (the build targets plain
// x86-64): multiplying six flags by six field ones sums them into the sixth field, where at most 6 fits.
int count_flags(std::uint64_t flags) {
  constexpr int kHalf = kCellEntryCapacity / 2;
  constexpr std::uint64_t kHalfOnes = kFieldOnes & ((std::uint64_t{1} << (kFieldBits * kHalf)) - 1);
  const auto sum = [&](std::uint64_t six) {
    return static_cast<int>((six * kHalfOnes) >> (kFieldBits * (kHalf - 1)) & 7);
  };
  return sum(flags & kHalfOnes) + sum(flags >> (kFieldBits * kHalf));
}

// Slots at most this full before the table grows, and this full after it grew: fuller tables probe further
// on a look-up, and the conditioning tick of a few events a second slows by 10 % at 90 %.
constexpr std::size_t kFullPercent = 80;
constexpr std::size_t kGrownPercent = 70;
constexpr std::size_t kMinGrowth = 8;  // slots, so that small tables do not grow one slot at a time
// Below this, erasing gives slots back (to kGrownPercent full): a weekday's own states of an hour go once
// the other weekdays catch up, and their slots with them.
constexpr std::size_t kEmptiedPercent = 25;

}  // namespace

EntryList CellState::entries() const {
  EntryList list;
  std::uint64_t f = fields();
  std::size_t n = 0;
  for (; f != 0; f >>= kFieldBits) list.items_[n++] = static_cast<EventType>((f & 7) - 1);
  list.size_ = static_cast<std::uint8_t>(n);
  return list;
}

int CellState::count_of(EventType type) const {
  // The fields equal to type + 1 become 0; the fields past the last entry become type + 1, not 0.
  const std::uint64_t differ = fields() ^ (kFieldOnes * (static_cast<std::uint64_t>(type) + 1));
  return kCellEntryCapacity - count_flags(nonzero_fields(differ));
}

void CellState::add_entry(EventType type) {
  const int count = count_flags(nonzero_fields(fields()));
  assert(count < kCapacity);
  set_fields(fields() | (static_cast<std::uint64_t>(type) + 1) << (kFieldBits * count));
}

template <typename Value>
Value& BasicCellTable<Value>::add(Key key) {
  assert(key < (Key{1} << kKeyBits));
  if ((size_ + 1) * 100 > slots_.size() * kFullPercent)
    rehash(std::max(slots_.size() + kMinGrowth, (size_ + 1) * 100 / kGrownPercent));
  return insert(key, Value{});
}

template <typename Value>
Value& BasicCellTable<Value>::insert(Key key, const Value& value) {
  Slot moving;
  static_cast<Value&>(moving) = value;
  set_key(moving, key);
  Slot* placed = nullptr;
  std::size_t i = home(key);
  for (std::size_t d = 0;; ++d, i = next(i)) {
    Slot& slot = slots_[i];
    if (vacant(slot)) {
      slot = moving;
      ++size_;
      reach_ = std::max(reach_, d);
      return placed != nullptr ? *placed : slot;
    }
    // The nearer of the two to its home gives way and moves on.
    const std::size_t other = distance(i, key_of(slot));
    if (other < d) {
      std::swap(slot, moving);
      if (placed == nullptr) placed = &slot;
      reach_ = std::max(reach_, d);
      d = other;
    }
  }
}

template <typename Value>
bool BasicCellTable<Value>::erase(Key key) {
  std::size_t i = index_of(key);
  if (i == slots_.size()) return false;
  // Backward shift: the cells after it that are away from home move one slot nearer.
  for (std::size_t j = next(i); !vacant(slots_[j]) && distance(j, key_of(slots_[j])) != 0; j = next(j)) {
    slots_[i] = slots_[j];
    i = j;
  }
  slots_[i].high_ = kVacant;
  --size_;
  if (size_ == 0) {
    std::vector<Slot>().swap(slots_);
    reach_ = 0;
  } else if (size_ * 100 < slots_.size() * kEmptiedPercent) {
    const std::size_t capacity = std::max(kMinGrowth, size_ * 100 / kGrownPercent);
    if (capacity < slots_.size()) rehash(capacity);
  }
  return true;
}

template <typename Value>
void BasicCellTable<Value>::rehash(std::size_t capacity) {
  assert(capacity > size_ && capacity <= std::numeric_limits<std::uint32_t>::max());
  std::vector<Slot> old(capacity);
  old.swap(slots_);
  for (Slot& slot : slots_) slot.high_ = kVacant;
  size_ = 0;
  reach_ = 0;
  for (const Slot& slot : old) {
    if (!vacant(slot)) insert(key_of(slot), slot);
  }
}

template <typename Value>
bool BasicCellTable<Value>::within(const BasicCellTable& other) const {
  for (const Slot& slot : slots_) {
    if (vacant(slot)) continue;
    const Value* there = other.find(key_of(slot));
    if (there == nullptr || !(*there == static_cast<const Value&>(slot))) return false;
  }
  return true;
}

template class BasicCellTable<CellState>;
template class BasicCellTable<WeekdayGroup>;

}  // namespace groundhog::conditioning
