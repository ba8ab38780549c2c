#pragma once

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

namespace groundhog::io {

/// Mappings and lists nested deeper than this are refused when a text is parsed: a scenario needs a
/// handful of levels, and yaml-cpp's own guard, far deeper, says only that the file is bad.
inline constexpr int kMaxYamlDepth = 100;

/// A YAML node read strictly: every value is checked for its type and range, every mapping refuses keys
/// that were not read, keys that are not plain names and keys given twice, and every problem is an
/// InputError "file:line:column: key.path: what is wrong".
class StrictNode {
 public:
  /// Parses a text of one YAML document, nested at most kMaxYamlDepth deep; a syntax error, a second
  /// document or deeper nesting is an InputError with its position.
  static StrictNode parse(const std::string& text, const std::string& source);
  /// Wraps a node read elsewhere; `path` names it in messages ("" for the document root).
  StrictNode(YAML::Node node, std::string path, std::shared_ptr<const std::string> source);

  /// `node`, somewhere below this one, and everything within it came from `label` (a command-line
  /// override, "--set a.b=1") rather than from the file: problems there are told at the label, with no
  /// line and column. Call on the root before reading; nodes read from it afterwards know.
  void given_by(const YAML::Node& node, const std::string& label);

  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }
  const std::string& source() const { return *source_; }
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }

  /// Where this node is, as fail() tells it: "file:line:column: key.path".
  std::string where() const;
  /// Its line in the file, from 1; 0 when an override gave it or the parser kept no position.
  int line() const;
  /// A problem with this node; when an override gave it, the error says which (InputError::given()).
  [[noreturn]] void fail(const std::string& message) const;
  /// A problem with the key `key` of this mapping, told at the key.
  [[noreturn]] void fail_key(const std::string& key, const std::string& message) const;

  // Mappings. Keys that are read are remembered, so that finish() can refuse the others. The first look
  // into a mapping refuses keys that are not plain names, and keys given twice (yaml-cpp keeps the first).
  bool has(const std::string& key) const;
  /// A required key; its absence is an error naming it.
  StrictNode operator[](const std::string& key) const;
  std::optional<StrictNode> optional(const std::string& key) const;
  /// Refuses any key of this mapping that has not been read, naming the keys it knows.
  void finish() const;

  // Sequences.
  std::vector<StrictNode> items() const;
  /// A sequence of exactly n items, or between min and max.
  std::vector<StrictNode> items(std::size_t min, std::size_t max) const;

  // Scalars, checked. Numbers must be finite, and written as numbers: a quoted "0.2" is text, refused
  // where a number is expected. A leading + is allowed, as YAML has it.
  double as_double() const;
  /// A number within [lo, hi], or > lo when lo_open.
  double as_double(double lo, double hi, bool lo_open = false) const;
  double as_positive() const;  ///< > 0
  std::int64_t as_int(std::int64_t lo, std::int64_t hi) const;
  /// A whole number of any size, held at `lo` or `hi` beyond them: for a field whose own check tells its
  /// range, with the number as written.
  std::int64_t as_int_clamped(std::int64_t lo, std::int64_t hi) const;
  bool as_bool() const;
  /// true or false, or 1 or 0 as configs written for C code have it (map_server's negate).
  bool as_flag() const;
  std::string as_string() const;
  /// One of a few names, as the value it stands for; anything else is an error listing the names.
  template <typename T>
  T as_choice(std::initializer_list<std::pair<std::string_view, T>> choices) const {
    std::vector<std::string_view> names;
    for (const auto& choice : choices) names.push_back(choice.first);
    return (choices.begin() + choice_index(names))->second;
  }
  /// [x, y]
  Eigen::Vector2d as_vec2() const;
  /// [x, y], each in [lo, hi].
  Eigen::Vector2d as_vec2(double lo, double hi) const;
  /// A time of day "HH:MM" or "HH:MM:SS" [s since midnight]; 24:00 is allowed as the end of a day.
  double as_time_of_day() const;
  /// A time of day within a day, 00:00 to 23:59:59: when something happens, which 24:00 would move to the
  /// next day.
  double as_time_in_day() const;

  // Shorthands for optional keys with defaults.
  double get(const std::string& key, double fallback) const;
  double get_positive(const std::string& key, double fallback) const;
  /// In (0, hi].
  double get_positive(const std::string& key, double fallback, double hi) const;
  double get_in(const std::string& key, double fallback, double lo, double hi) const;
  bool get(const std::string& key, bool fallback) const;
  std::string get(const std::string& key, const std::string& fallback) const;

 private:
  // What is known of a mapping's keys, shared by the copies of a node.
  struct Keys {
    std::set<std::string> used;   // read
    std::set<std::string> known;  // asked for
    bool checked = false;         // plain names, none given twice
  };

  // Where a part of the tree came from, when not from the file.
  struct Given {
    YAML::Node node;
    std::shared_ptr<const std::string> label;
  };

  /// A node below this one; `owner` (the value, for a key) says whether an override gave it.
  StrictNode child(YAML::Node node, std::string path, const YAML::Node& owner) const;
  std::string child_path(const std::string& key) const;
  // fail(), with whether the problem is that this node is a key the mapping does not know.
  [[noreturn]] void fail_as(const std::string& message, bool unknown_key) const;
  std::string position() const;
  bool quoted() const;
  std::string describe_type() const;
  void check_keys() const;
  std::size_t choice_index(const std::vector<std::string_view>& names) const;

  YAML::Node node_;
  std::string path_;
  std::shared_ptr<const std::string> source_;
  bool at_line_ = true;  // false when given by an override: its marks are of the override's own text
  std::shared_ptr<std::vector<Given>> given_;  // shared by all nodes of a document; made by given_by
  std::shared_ptr<Keys> keys_ = std::make_shared<Keys>();
};

}  // namespace groundhog::io
