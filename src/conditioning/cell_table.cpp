#include <algorithm>
#include <cassert>
#include <limits>
#include <utility>

#include <groundhog/conditioning/cell_table.h>

namespace groundhog::conditioning {
namespace {

constexpr std::uint32_t kBase = kEventTypeCount;
// The largest number of kCellEntryCapacity digits, each at most kBase.
constexpr std::uint64_t largest_digits() {
  std::uint64_t n = 0;
  for (int i = 0; i < kCellEntryCapacity; ++i) n = n * kBase + kBase;
  return n;
}
static_assert(largest_digits() < 0xFFFF'FFFFu, "every list of entries is a number below the vacant mark");

// f(type index) for each entry of the number, the first entry first.
template <typename F>
void for_each_digit(std::uint32_t digits, F&& f) {
  for (std::uint32_t rest = digits; rest != 0; rest = (rest - 1) / kBase) f((rest - 1) % kBase);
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
  std::size_t n = 0;
  for_each_digit(digits_, [&](std::uint32_t type) { list.items_[n++] = static_cast<EventType>(type); });
  list.size_ = static_cast<std::uint8_t>(n);
  return list;
}

int CellState::count_of(EventType type) const {
  int count = 0;
  for_each_digit(digits_, [&](std::uint32_t t) { count += t == static_cast<std::uint32_t>(type) ? 1 : 0; });
  return count;
}

void CellState::add_entry(EventType type) {
  // The new entry is the highest digit: type + 1 times the base to the power of the entries stored.
  std::uint32_t place = 1;
  int count = 0;
  for_each_digit(digits_, [&](std::uint32_t) {
    place *= kBase;
    ++count;
  });
  assert(count < kCapacity);
  digits_ += (static_cast<std::uint32_t>(type) + 1) * place;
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
  slots_[i].digits_ = kVacant;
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
  for (Slot& slot : slots_) slot.digits_ = kVacant;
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
