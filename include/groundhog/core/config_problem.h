#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <typeindex>
#include <typeinfo>

namespace groundhog {

/// What is wrong with a config: the field at fault and why. Each module's find_problem gives the first one it
/// sees; a reader that filled the config knows where each field came from and points there.
struct ConfigProblem {
  /// The value at fault, an address within the config that was checked, and its type: a struct and its
  /// first member share an address.
  const void* field = nullptr;
  std::type_index type = typeid(void);
  std::string key;    ///< the field's name, dotted from the config checked ("beta.danger")
  std::string what;   ///< "must be in (0, 1]"; empty when nothing is wrong
  std::string value;  ///< the number at fault as text, when the problem is one number's ("0")

  explicit operator bool() const { return !what.empty(); }
  /// "beta.danger: must be in (0, 1], not 0"
  std::string message() const;
};

/// The shortest text that reads back as exactly the same double ("51", "24.99", "0.30000000000000004").
std::string shortest_text(double value);
/// "%.*f" without trailing zeros, for what people read: (2, 1) -> "2", (0.5, 2) -> "0.5", -0 -> "0".
std::string fixed_text(double value, int max_decimals);

/// Collects the first problem of a config, check by check: later checks do nothing once one has failed.
class ConfigCheck {
 public:
  /// lo <= value <= hi, or lo < value when lo_open.
  ConfigCheck& in(const double& value, std::string_view key, double lo, double hi, bool lo_open = false);
  ConfigCheck& in(const int& value, std::string_view key, int lo, int hi);
  ConfigCheck& in(const std::int64_t& value, std::string_view key, std::int64_t lo, std::int64_t hi);
  /// An angle or turn rate [rad, rad/s] within [lo_deg, hi_deg], said in degrees as the files write it
  /// (their keys end in _deg).
  ConfigCheck& degrees_in(const double& value, std::string_view key, double lo_deg, double hi_deg,
                          bool lo_open = false);
  /// 0 < value <= hi.
  ConfigCheck& positive(const double& value, std::string_view key, double hi);
  /// A rule of its own: when ok is false, `what` is the problem with `field`.
  template <typename T>
  ConfigCheck& that(bool ok, const T* field, std::string_view key, std::string_view what) {
    if (!failed() && !ok) first_ = {field, typeid(T), std::string(key), std::string(what), ""};
    return *this;
  }
  /// The problem of a part, its key prefixed with the part's ("robot" and "radius" make "robot.radius").
  ConfigCheck& part(ConfigProblem problem, std::string_view prefix);

  bool failed() const { return static_cast<bool>(first_); }
  const ConfigProblem& problem() const& { return first_; }
  ConfigProblem problem() && { return std::move(first_); }

 private:
  template <typename Int>
  ConfigCheck& whole_in(const Int& value, std::string_view key, Int lo, Int hi);

  ConfigProblem first_;
};

}  // namespace groundhog
