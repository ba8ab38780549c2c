// planner_ab: what its two sides, each one tree's planner, offer the program that times them in turn.
#pragma once

#include <cstdint>
#include <memory>

namespace planner_ab {

// One tree's planner holding one benchmark grid and its learned cost.
class Planner {
 public:
  virtual ~Planner() = default;
  virtual double cost() const = 0;            // of its first plan [m-equivalent]; < 0 when it found none
  virtual std::int64_t expanded() const = 0;  // cells its first plan expanded
  virtual double shortest(int plans) = 0;     // the shortest of `plans` plans [s]; < 0 if one differed
};

std::unique_ptr<Planner> make_base(int size, bool maze);  // the tree named by GROUNDHOG_AB_BASE
std::unique_ptr<Planner> make_tree(int size, bool maze);  // this tree

}  // namespace planner_ab
