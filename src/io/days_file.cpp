#include <algorithm>
#include <cmath>

#include <groundhog/core/input_error.h>
#include <groundhog/io/atomic_file.h>
#include <groundhog/io/days_file.h>
#include <groundhog/io/text_format.h>

namespace groundhog::io {
namespace {

// Decimals in the file: mm of distance, tenths of a second, and the ratio to 1e-4.
constexpr int kDistanceDecimals = 3;
constexpr int kMeanErrandDecimals = 1;
constexpr int kRatioDecimals = 4;

std::string_view header_names() { return kDaysHeader.substr(0, kDaysHeader.size() - 1); }

std::vector<std::string_view> split_at_commas(std::string_view line) {
  std::vector<std::string_view> cells;
  for (std::size_t start = 0; start <= line.size();) {
    const std::size_t comma = std::min(line.find(',', start), line.size());
    cells.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
  return cells;
}

std::string optional_fixed(const std::optional<double>& value, int decimals) {
  return value ? format_fixed(*value, decimals) : "";
}

// The cells of one row, split at commas; the header names them.
class RowReader {
 public:
  RowReader(const std::vector<std::string_view>& cells, const std::string& source, int line)
      : cells_(cells), source_(source), line_(line) {}

  template <typename T>
  T count(std::size_t column, T min = 0) const {
    const std::optional<T> value = parse_number<T>(cells_[column]);
    if (!value || *value < min) {
      fail(std::string(name(column)) + " must be a whole number of at least " + std::to_string(min) +
           ", not '" + std::string(cells_[column]) + "'");
    }
    return *value;
  }

  template <typename T>
  T count_in(std::size_t column, T min, T max) const {
    const std::optional<T> value = parse_number<T>(cells_[column]);
    if (!value || *value < min || *value > max) {
      fail(std::string(name(column)) + " must be a whole number from " + std::to_string(min) + " to " +
           std::to_string(max) + ", not '" + std::string(cells_[column]) + "'");
    }
    return *value;
  }

  double amount(std::size_t column) const {
    const std::optional<double> value = parse_number<double>(cells_[column]);
    if (!value || !std::isfinite(*value) || *value < 0.0) {
      fail(std::string(name(column)) + " must be a number of at least 0, not '" +
           std::string(cells_[column]) + "'");
    }
    return *value;
  }

  // Empty where the day had nothing to measure it by.
  std::optional<double> optional_amount(std::size_t column) const {
    if (cells_[column].empty()) return std::nullopt;
    return amount(column);
  }

  Weekday weekday(std::size_t column) const {
    const std::optional<Weekday> value = parse_weekday(cells_[column]);
    if (!value) fail("the weekday must be Mon..Fri");
    return *value;
  }

 private:
  static std::string_view name(std::size_t column) { return split_at_commas(header_names())[column]; }

  [[noreturn]] void fail(const std::string& message) const { throw InputError::at(source_, line_, message); }

  const std::vector<std::string_view>& cells_;
  const std::string& source_;
  int line_;
};

}  // namespace

std::string format_day(const DayRecord& d) {
  return std::to_string(d.day + 1) + ',' + std::string(weekday_name(d.weekday)) + ',' +
         std::to_string(d.errands) + ',' + std::to_string(d.errands_ok) + ',' + std::to_string(d.bumps) +
         ',' + std::to_string(d.dangers) + ',' + std::to_string(d.approaches) + ',' +
         format_fixed(d.distance, kDistanceDecimals) + ',' + std::to_string(d.approached) + ',' +
         std::to_string(d.timeouts) + ',' + optional_fixed(d.mean_errand_time, kMeanErrandDecimals) + ',' +
         optional_fixed(d.path_over_shortest, kRatioDecimals) + ',' + std::to_string(d.replans) + ',' +
         std::to_string(d.updates) + ',' + std::to_string(d.off_grid_events) + '\n';
}

std::vector<DayRecord> parse_days(std::string_view text, const std::string& source) {
  LineReader lines(text);
  if (!lines.next()) throw InputError::at(source, 0, "empty, expected the header of a days.csv file");
  if (lines.words().size() != 1 || lines.words()[0] != header_names()) {
    throw InputError::at(source, lines.number(),
                         "not a days.csv file (its header must be " + std::string(header_names()) + ")");
  }
  const std::size_t columns = split_at_commas(header_names()).size();
  std::vector<DayRecord> days;
  while (lines.next()) {
    const std::vector<std::string_view> cells = split_at_commas(lines.words()[0]);
    if (lines.words().size() != 1 || cells.size() != columns) {
      throw InputError::at(source, lines.number(),
                           "a row of days.csv has the header's " + std::to_string(columns) +
                               " columns, separated by commas without spaces");
    }
    const RowReader row(cells, source, lines.number());
    DayRecord& d = days.emplace_back();
    d.day = row.count_in<std::int64_t>(0, 1, kMaxDayNumber) - 1;
    d.weekday = row.weekday(1);
    d.errands = row.count<int>(2);
    d.errands_ok = row.count<int>(3);
    d.bumps = row.count<int>(4);
    d.dangers = row.count<int>(5);
    d.approaches = row.count<int>(6);
    d.distance = row.amount(7);
    d.approached = row.count<int>(8);
    d.timeouts = row.count<int>(9);
    d.mean_errand_time = row.optional_amount(10);
    d.path_over_shortest = row.optional_amount(11);
    d.replans = row.count<int>(12);
    d.updates = row.count<std::int64_t>(13);
    d.off_grid_events = row.count<std::int64_t>(14);
  }
  return days;
}

std::vector<DayRecord> load_days(const std::filesystem::path& path) {
  return parse_days(read_file(path), path.string());
}

}  // namespace groundhog::io
