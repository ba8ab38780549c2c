#include "search_tiles.h"

#include <cassert>
#include <memory>

namespace groundhog::planning::detail {

Tiles::Tiles(int columns, int rows)
    : columns_(static_cast<std::size_t>(columns)),
      directory_(static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows), nullptr) {}

Tiles::Tiles(const Tiles& other) : columns_(other.columns_), directory_(other.directory_.size()) {
  pool_.reserve(other.pool_.size());
  for (std::size_t k = 0; k < directory_.size(); ++k) {
    if (other.directory_[k] == nullptr) continue;
    pool_.push_back(std::make_unique<Tile>(*other.directory_[k]));
    directory_[k] = pool_.back().get();
  }
}

Tiles& Tiles::operator=(const Tiles& other) {
  if (this != &other) *this = Tiles(other);
  return *this;
}

Tile& Tiles::add(int tx, int ty) {
  Tile*& slot = directory_[static_cast<std::size_t>(ty) * columns_ + static_cast<std::size_t>(tx)];
  assert(slot == nullptr);
  pool_.push_back(std::make_unique<Tile>());
  slot = pool_.back().get();
  return *slot;
}

}  // namespace groundhog::planning::detail
