#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <groundhog/core/input_error.h>
#include <groundhog/io/atomic_file.h>
#include <groundhog/io/days_file.h>

namespace groundhog::io {
namespace {

using ::testing::HasSubstr;

// A Tuesday with errands done, and a Wednesday with none (its mean and ratio empty).
std::vector<DayRecord> sample_days() {
  DayRecord tuesday;
  tuesday.day = 1;
  tuesday.weekday = Weekday::kTuesday;
  tuesday.errands = 6;
  tuesday.errands_ok = 5;
  tuesday.bumps = 7;
  tuesday.dangers = 1;
  tuesday.approaches = 3;
  tuesday.distance = 312.125;
  tuesday.approached = 2;
  tuesday.timeouts = 1;
  tuesday.mean_errand_time = 87.5;
  tuesday.path_over_shortest = 1.0625;
  tuesday.replans = 40;
  tuesday.updates = 123456789012;
  tuesday.off_grid_events = 4;
  DayRecord wednesday;
  wednesday.day = 2;
  wednesday.weekday = Weekday::kWednesday;
  return {tuesday, wednesday};
}

std::string sample_text() {
  std::string text(kDaysHeader);
  for (const DayRecord& day : sample_days()) text += format_day(day);
  return text;
}

void expect_same(const DayRecord& a, const DayRecord& b) {
  EXPECT_EQ(a.day, b.day);
  EXPECT_EQ(a.weekday, b.weekday);
  EXPECT_EQ(a.errands, b.errands);
  EXPECT_EQ(a.errands_ok, b.errands_ok);
  EXPECT_EQ(a.bumps, b.bumps);
  EXPECT_EQ(a.dangers, b.dangers);
  EXPECT_EQ(a.approaches, b.approaches);
  EXPECT_EQ(a.distance, b.distance);
  EXPECT_EQ(a.approached, b.approached);
  EXPECT_EQ(a.timeouts, b.timeouts);
  EXPECT_EQ(a.mean_errand_time, b.mean_errand_time);
  EXPECT_EQ(a.path_over_shortest, b.path_over_shortest);
  EXPECT_EQ(a.replans, b.replans);
  EXPECT_EQ(a.updates, b.updates);
  EXPECT_EQ(a.off_grid_events, b.off_grid_events);
}

// The rows are the documented columns: the day counted from 1, mm of distance, empty means without errands.
TEST(DaysFile, WritesTheDocumentedColumns) {
  EXPECT_EQ(sample_text(),
            "day,weekday,errands,errands_ok,bumps,dangers,approaches,distance_m,approached,timeouts,"
            "mean_errand_s,path_over_shortest,replans,updates,off_grid_events\n"
            "2,Tue,6,5,7,1,3,312.125,2,1,87.5,1.0625,40,123456789012,4\n"
            "3,Wed,0,0,0,0,0,0.000,0,0,,,0,0,0\n");
}

// Written and read again, every day comes back as it was.
TEST(DaysFile, RoundTripGivesTheSameDays) {
  const std::vector<DayRecord> days = sample_days();
  const std::vector<DayRecord> read = parse_days(sample_text(), "days.csv");
  ASSERT_EQ(read.size(), days.size());
  for (std::size_t i = 0; i < days.size(); ++i) {
    SCOPED_TRACE(i);
    expect_same(read[i], days[i]);
  }
}

// A file is read as its text is.
TEST(DaysFile, LoadsAFile) {
  const std::filesystem::path file = std::filesystem::path(::testing::TempDir()) / "groundhog_days.csv";
  write_file_atomically(file, sample_text());
  EXPECT_EQ(load_days(file).size(), 2u);
}

// The message of the InputError a text throws, or "" if it reads.
std::string error_of(const std::string& text) {
  try {
    parse_days(text, "base/days.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Each problem is named with the file and its line.
TEST(DaysFile, BadInputNamesTheFileAndLine) {
  const std::string header(kDaysHeader);
  const std::string row = "1,Mon,6,5,7,1,3,312.125,2,1,87.5,1.0625,40,12,4\n";
  EXPECT_EQ(error_of(""), "base/days.csv: empty, expected the header of a days.csv file");
  EXPECT_THAT(error_of("day,weekday,bumps\n" + row), HasSubstr("base/days.csv:1: not a days.csv file"));
  EXPECT_EQ(
      error_of(header + row + "1,Mon,6\n"),
      "base/days.csv:3: a row of days.csv has the header's 15 columns, separated by commas without spaces");
  EXPECT_EQ(error_of(header + "1,Sun,6,5,7,1,3,312.125,2,1,87.5,1.0625,40,12,4\n"),
            "base/days.csv:2: the weekday must be Mon..Fri");
  EXPECT_EQ(error_of(header + "0,Mon,6,5,7,1,3,312.125,2,1,87.5,1.0625,40,12,4\n"),
            "base/days.csv:2: day must be a whole number from 1 to 200000, not '0'");
  EXPECT_EQ(error_of(header + "1,Mon,6,5,-7,1,3,312.125,2,1,87.5,1.0625,40,12,4\n"),
            "base/days.csv:2: bumps must be a whole number of at least 0, not '-7'");
  EXPECT_EQ(error_of(header + "1,Mon,6,5,7,1,3,far,2,1,87.5,1.0625,40,12,4\n"),
            "base/days.csv:2: distance_m must be a number of at least 0, not 'far'");
  EXPECT_EQ(error_of(header + "1,Mon,6,5,7,1,3,312.125,2,1,nan,1.0625,40,12,4\n"),
            "base/days.csv:2: mean_errand_s must be a number of at least 0, not 'nan'");
}

// A day number beyond the longest run a scenario allows is refused, with its file and line: drawn, it would
// take a picture of a billion days.
TEST(DaysFile, DayBeyondTheLongestRunIsRefused) {
  const std::string header(kDaysHeader);
  EXPECT_EQ(error_of(header + "1000000000,Mon,6,5,7,1,3,312.125,2,1,87.5,1.0625,40,12,4\n"),
            "base/days.csv:2: day must be a whole number from 1 to 200000, not '1000000000'");
  EXPECT_EQ(error_of(header + "200000,Mon,6,5,7,1,3,312.125,2,1,87.5,1.0625,40,12,4\n"), "");
}

// A missing file is bad input too, named.
TEST(DaysFile, MissingFileIsAnInputError) {
  try {
    load_days("no/such/days.csv");
    FAIL() << "read a missing file";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no/such/days.csv"));
  }
}

}  // namespace
}  // namespace groundhog::io
