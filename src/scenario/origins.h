#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <typeindex>
#include <utility>

#include <groundhog/core/config_problem.h>
#include <groundhog/io/strict_yaml.h>

namespace groundhog::scenario::detail {

/// Where each value of a config came from in the file: the reader notes the node of every field it fills and
/// of every section, so that a problem a module's find_problem finds is told at the file's line and column.
class Origins {
 public:
  /// `field` was read from `node`. Fields are told apart by address and type: a struct, its first member
  /// and that member's first element share an address.
  template <typename T>
  void field(const T& field, const io::StrictNode& node) {
    // try_emplace, never assignment: assigning a yaml-cpp node writes into the document.
    fields_.try_emplace({static_cast<const void*>(&field), std::type_index(typeid(T))}, node);
  }
  /// The fields of `section` were read from `node`, or left at their defaults there.
  template <typename T>
  void section(const T& section, const io::StrictNode& node) {
    const auto* begin = reinterpret_cast<const std::byte*>(&section);
    sections_.try_emplace({begin, begin + sizeof(T)}, node);
  }

  /// Throws the problem as an InputError at the node its field came from; at the innermost section holding
  /// the field when the file left it at its default; at `root` when neither is known.
  [[noreturn]] void fail(const ConfigProblem& problem, const io::StrictNode& root) const;

 private:
  std::optional<io::StrictNode> innermost_section(const void* field) const;

  std::map<std::pair<const void*, std::type_index>, io::StrictNode> fields_;
  std::map<std::pair<const std::byte*, const std::byte*>, io::StrictNode> sections_;
};

}  // namespace groundhog::scenario::detail
