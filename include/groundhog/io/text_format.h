#pragma once

#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <vector>

namespace groundhog::io {

/// The shortest text that reads back as exactly the same double ("51", "24.99", "0.30000000000000004").
std::string format_number(double value);
/// A number with a fixed count of decimals, for CSV columns meant to be read by people too.
std::string format_fixed(double value, int decimals);

/// A CSV field as RFC 4180 writes it: as it is, or in double quotes (inner ones doubled) when it holds a
/// comma, a quote or a line break.
std::string csv_field(std::string_view text);
/// The records of a CSV text as RFC 4180 has them (quoted fields may hold commas, quotes and line breaks);
/// a line break is "\n" or "\r\n", a last line may lack it. Unbalanced quotes end with the text.
std::vector<std::vector<std::string>> parse_csv(std::string_view text);

/// The whole word as a number, or nothing (no sign games, no trailing text).
template <typename T>
std::optional<T> parse_number(std::string_view word) {
  T value{};
  const char* end = word.data() + word.size();
  const auto [ptr, error] = std::from_chars(word.data(), end, value);
  if (error != std::errc() || ptr != end || word.empty()) return std::nullopt;
  return value;
}

/// Whether the whole word is a number, but beyond what T holds.
template <typename T>
bool out_of_range(std::string_view word) {
  T value{};
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
  return error == std::errc::result_out_of_range && end == word.data() + word.size();
}

/// The whole word as a finite T, or fail(message) saying why it is not one, the word named `what`: not a
/// number, beyond what T holds, or (a floating-point T) not finite. `fail` does not return.
template <typename T, typename Fail>
T read_number(std::string_view word, std::string_view what, const Fail& fail) {
  const std::optional<T> value = parse_number<T>(word);
  if (!value) {
    fail(std::string(what) + (out_of_range<T>(word) ? " is out of range: '" : " is not a number: '") +
         std::string(word) + "'");
  }
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(*value)) fail(std::string(what) + " must be finite, not " + std::string(word));
  }
  return *value;
}

/// Walks a text line by line, skipping blank lines and lines starting with '#', splitting each into words
/// at spaces, tabs and carriage returns. Line numbers start at 1.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}

  /// Moves to the next line with words; false at the end of the text.
  bool next();
  const std::vector<std::string_view>& words() const { return words_; }
  /// The number of the current line (the last one read at the end of the text).
  int number() const { return number_; }

 private:
  std::string_view text_;
  std::size_t offset_ = 0;
  int number_ = 0;
  std::vector<std::string_view> words_;
};

}  // namespace groundhog::io
