#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <type_traits>
#include <vector>

#include <groundhog/conditioning/event.h>

namespace groundhog::conditioning {

/// Entries a cell holds at most: every type twice.
inline constexpr int kCellEntryCapacity = 2 * kEventTypeCount;

/// A cell's entries in the order they were stored.
class EntryList {
 public:
  const EventType* begin() const { return items_.data(); }
  const EventType* end() const { return items_.data() + size_; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  EventType operator[](std::size_t i) const { return items_[i]; }

 private:
  friend class CellState;
  std::array<EventType, kCellEntryCapacity> items_{};
  std::uint8_t size_ = 0;
};

/// What one cell remembers at one hour: its associative strength and the event types met there (4.2).
class CellState {
 public:
  /// Room for every type at most twice; a config may allow fewer, never more (find_problem checks).
  static constexpr int kCapacity = kCellEntryCapacity;

  CellState() = default;
  /// V and the entries in the order given.
  explicit CellState(double v_in, std::initializer_list<EventType> stored = {}) : v(v_in) {
    for (EventType type : stored) add_entry(type);
  }

  double v = 0.0;  ///< associative strength, lambda_absent..lambda_present

  EntryList entries() const;
  int count_of(EventType type) const;
  /// Stores the type; the caller keeps the per-type limit.
  void add_entry(EventType type);
  void clear_entries() { digits_ = 0; }

  /// The same V to the bit (0 and -0 differ, as the memory file writes them) and the same entries.
  friend bool operator==(const CellState& a, const CellState& b) {
    return std::bit_cast<std::uint64_t>(a.v) == std::bit_cast<std::uint64_t>(b.v) && a.digits_ == b.digits_;
  }

 private:
  template <typename>
  friend class BasicCellTable;

  // The entries as the digits of a bijective base-6 numeral, type + 1 each, the first entry the lowest: every
  // list of up to 12 entries has one number below 2^32, so that a state is 12 B and the 4 B its alignment
  // leaves hold a table's key (and a weekday group's weekdays).
  std::uint32_t digits_ = 0;
};

/// A state that some weekdays of one hour hold alike (weekday-and-hour keying keeps each distinct state of
/// an hour and cell once, with the weekdays that hold it). The weekdays sit in the state's tail padding.
struct WeekdayGroup : CellState {
  std::uint8_t weekdays = 0;  ///< bit d for Weekday d; never 0 in a table

  friend bool operator==(const WeekdayGroup& a, const WeekdayGroup& b) {
    return static_cast<const CellState&>(a) == static_cast<const CellState&>(b) && a.weekdays == b.weekdays;
  }
};

/// Cells by a 24-bit key: an open-addressing hash table (Robin Hood, linear probing) of slots kept between
/// 70 % and 80 % full as it grows, and given back as it empties. Its slots are 16 B, a state or a weekday
/// group and the key, so that a stored cell costs 20 to 23 B. Adding or erasing a cell moves others: a
/// pointer into the table holds until the next touch of a new key or erase.
template <typename Value>
class BasicCellTable {
  static_assert(std::is_base_of_v<CellState, Value>, "a table holds states");

 public:
  using value_type = Value;
  using Key = std::uint32_t;
  static constexpr int kKeyBits = 24;

  std::size_t size() const { return size_; }
  /// Slots allocated, used or not.
  std::size_t capacity() const { return slots_.size(); }
  /// Heap the slots take [B].
  std::size_t allocated_bytes() const { return slots_.capacity() * sizeof(Slot); }

  const Value* find(Key key) const {
    const std::size_t i = index_of(key);
    return i == slots_.size() ? nullptr : &slots_[i];
  }
  Value* find(Key key) { return const_cast<Value*>(static_cast<const BasicCellTable&>(*this).find(key)); }
  /// The key's value, added empty if it was not there.
  Value& touch(Key key) {
    const std::size_t i = index_of(key);
    return i == slots_.size() ? add(key) : slots_[i];
  }
  /// Forgets the key, and gives slots back once the table is a quarter full; false if it was not there.
  bool erase(Key key);

  /// f(Key, const Value&) for every cell, in slot order (which depends on the keys and their history).
  template <typename F>
  void for_each(F&& f) const {
    for (const Slot& slot : slots_) {
      if (!vacant(slot)) f(key_of(slot), static_cast<const Value&>(slot));
    }
  }

  /// The same keys with the same values, in whatever slots.
  friend bool operator==(const BasicCellTable& a, const BasicCellTable& b) {
    return a.size_ == b.size_ && a.within(b);
  }

 private:
  // A value with its key in the value's tail padding (a non-POD base's padding may hold a derived class's
  // members), so that assigning a value through touch() leaves the key alone.
  struct Slot : Value {
    std::array<std::uint8_t, 3> key{};  // little end first
  };
  static_assert(sizeof(Slot) == 16, "a slot is a value and its key in 16 B");

  // digits_ of a slot that holds no cell: no list of entries has it.
  static constexpr std::uint32_t kVacant = 0xFFFF'FFFF;
  static bool vacant(const Slot& slot) { return slot.digits_ == kVacant; }
  static Key key_of(const Slot& slot) {
    return Key{slot.key[0]} | Key{slot.key[1]} << 8 | Key{slot.key[2]} << 16;
  }
  static void set_key(Slot& slot, Key key) {
    slot.key = {static_cast<std::uint8_t>(key), static_cast<std::uint8_t>(key >> 8),
                static_cast<std::uint8_t>(key >> 16)};
  }

  // The slot a key hashes to: Fibonacci hashing, its high bits scaled to the capacity.
  std::size_t home(Key key) const {
    return static_cast<std::size_t>((std::uint64_t{key * 0x9E37'79B1u} * slots_.size()) >> 32);
  }
  // How far slot i is from the home of the key it holds.
  std::size_t distance(std::size_t i, Key key) const {
    const std::size_t h = home(key);
    return i >= h ? i - h : i + slots_.size() - h;
  }
  std::size_t next(std::size_t i) const { return i + 1 == slots_.size() ? 0 : i + 1; }
  // Index of the key's slot, or capacity() when it is not there: it is within reach of its home, before the
  // first vacant slot.
  std::size_t index_of(Key key) const {
    if (size_ == 0) return slots_.size();
    std::size_t i = home(key);
    for (std::size_t d = 0; d <= reach_; ++d, i = next(i)) {
      const Slot& slot = slots_[i];
      if (vacant(slot)) break;
      if (key_of(slot) == key) return i;
    }
    return slots_.size();
  }
  // Adds a key that is not there, growing the table first if it is full.
  Value& add(Key key);
  // Puts a new key in; it must not be there and there must be a vacant slot.
  Value& insert(Key key, const Value& value);
  void rehash(std::size_t capacity);
  // Whether every cell here is in `other` with the same value.
  bool within(const BasicCellTable& other) const;

  std::vector<Slot> slots_;  // sized exactly: never pushed to, so its capacity is its size
  std::size_t size_ = 0;
  std::size_t reach_ = 0;  // no cell is further than this from its home (slots); Robin Hood keeps it small
};

using CellTable = BasicCellTable<CellState>;
using GroupTable = BasicCellTable<WeekdayGroup>;
extern template class BasicCellTable<CellState>;
extern template class BasicCellTable<WeekdayGroup>;

}  // namespace groundhog::conditioning
