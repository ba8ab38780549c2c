#include <array>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdio>

#include <groundhog/core/config_problem.h>
#include <groundhog/core/pose2.h>

namespace groundhog {
namespace {

// Degrees back from radians, rounded to what a file would have written: 4000° must not read 4000.0000000005.
std::string degrees_text(double radians) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), rad_to_deg(radians),
                                    std::chars_format::general, 12);
  assert(result.ec == std::errc());
  return std::string(buffer.data(), result.ptr);
}

std::string range_text(const std::string& lo, const std::string& hi, bool lo_open) {
  return "must be in " + std::string(lo_open ? "(" : "[") + lo + ", " + hi + "]";
}

}  // namespace

std::string shortest_text(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  assert(result.ec == std::errc());
  return std::string(buffer.data(), result.ptr);
}

std::string fixed_text(double value, int max_decimals) {
  std::array<char, 64> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%.*f", max_decimals, value);
  std::string text = buffer.data();
  if (text.find('.') != std::string::npos) {
    while (text.back() == '0') text.pop_back();
    if (text.back() == '.') text.pop_back();
  }
  if (text == "-0") text = "0";
  return text;
}

std::string ConfigProblem::message() const {
  return key + ": " + what + (value.empty() ? "" : ", not " + value);
}

ConfigCheck& ConfigCheck::in(const double& value, std::string_view key, double lo, double hi, bool lo_open) {
  // Written so that NaN fails too.
  const bool ok = lo_open ? value > lo && value <= hi : value >= lo && value <= hi;
  if (!failed() && !ok)
    first_ = {&value, typeid(value), std::string(key),
              range_text(shortest_text(lo), shortest_text(hi), lo_open), shortest_text(value)};
  return *this;
}

template <typename Int>
ConfigCheck& ConfigCheck::whole_in(const Int& value, std::string_view key, Int lo, Int hi) {
  if (!failed() && (value < lo || value > hi)) {
    first_ = {&value, typeid(value), std::string(key),
              "must be in " + std::to_string(lo) + ".." + std::to_string(hi), std::to_string(value)};
  }
  return *this;
}

ConfigCheck& ConfigCheck::in(const int& value, std::string_view key, int lo, int hi) {
  return whole_in(value, key, lo, hi);
}

ConfigCheck& ConfigCheck::in(const std::int64_t& value, std::string_view key, std::int64_t lo,
                             std::int64_t hi) {
  return whole_in(value, key, lo, hi);
}

ConfigCheck& ConfigCheck::degrees_in(const double& value, std::string_view key, double lo_deg, double hi_deg,
                                     bool lo_open) {
  const double lo = deg_to_rad(lo_deg);
  const double hi = deg_to_rad(hi_deg);
  const bool ok = lo_open ? value > lo && value <= hi : value >= lo && value <= hi;
  if (!failed() && !ok) {
    first_ = {&value, typeid(value), std::string(key),
              range_text(shortest_text(lo_deg), shortest_text(hi_deg), lo_open), degrees_text(value)};
  }
  return *this;
}

ConfigCheck& ConfigCheck::positive(const double& value, std::string_view key, double hi) {
  return in(value, key, 0.0, hi, true);
}

ConfigCheck& ConfigCheck::part(ConfigProblem problem, std::string_view prefix) {
  if (!failed() && problem) {
    if (!prefix.empty()) problem.key = std::string(prefix) + "." + problem.key;
    first_ = std::move(problem);
  }
  return *this;
}

}  // namespace groundhog
