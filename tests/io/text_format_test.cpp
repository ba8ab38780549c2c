#include <limits>

#include <gtest/gtest.h>

#include <groundhog/io/text_format.h>

namespace groundhog::io {
namespace {

// Doubles print in their shortest exact form and read back bit for bit.
TEST(TextFormat, NumbersRoundTrip) {
  EXPECT_EQ(format_number(51.0), "51");
  EXPECT_EQ(format_number(0.1 + 0.2), "0.30000000000000004");
  for (double x : {24.99, 1e-300, -3.5, 123456.789, std::numeric_limits<double>::max()}) {
    EXPECT_EQ(parse_number<double>(format_number(x)), x);
  }
}

// Fixed decimals round, and never print a negative zero.
TEST(TextFormat, FixedDecimals) {
  EXPECT_EQ(format_fixed(24.99, 4), "24.9900");
  EXPECT_EQ(format_fixed(-0.00001, 4), "0.0000");
  EXPECT_EQ(format_fixed(-1.5, 1), "-1.5");
}

// A number must be the whole word.
TEST(TextFormat, ParseRefusesPartialWords) {
  EXPECT_FALSE(parse_number<int>("12x").has_value());
  EXPECT_FALSE(parse_number<int>("").has_value());
  EXPECT_FALSE(parse_number<int>("1.5").has_value());
  EXPECT_EQ(parse_number<int>("-7"), -7);
}

// Lines split into words; blank and comment lines are skipped; numbers count every line.
TEST(LineReader, SkipsBlankAndCommentLines) {
  LineReader reader("# header\n\nfirst  line\r\n\t# indented comment\nsecond\tline");
  ASSERT_TRUE(reader.next());
  EXPECT_EQ(reader.number(), 3);
  ASSERT_EQ(reader.words().size(), 2u);
  EXPECT_EQ(reader.words()[1], "line");
  ASSERT_TRUE(reader.next());
  EXPECT_EQ(reader.number(), 5);
  EXPECT_EQ(reader.words()[0], "second");
  EXPECT_FALSE(reader.next());
}

}  // namespace
}  // namespace groundhog::io

namespace groundhog::io {
namespace {

// RFC 4180: a field with a comma, a quote or a line break is quoted, its quotes doubled; others are as they
// are.
TEST(CsvField, QuotesOnlyWhatNeedsIt) {
  EXPECT_EQ(csv_field("stair edge"), "stair edge");
  EXPECT_EQ(csv_field("crowd_flows[0]"), "crowd_flows[0]");
  EXPECT_EQ(csv_field("box, big"), "\"box, big\"");
  EXPECT_EQ(csv_field("the \"red\" box"), "\"the \"\"red\"\" box\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
}

}  // namespace
}  // namespace groundhog::io

namespace groundhog::io {
namespace {

// What csv_field writes, parse_csv reads back; CRLF ends a record as LF does.
TEST(ParseCsv, ReadsQuotedFieldsBack) {
  const std::string text =
      "name,hurt\r\n" + csv_field("box, \"big\"") + ",3\n" + csv_field("two\nlines") + ",\n";
  const auto records = parse_csv(text);
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[0], (std::vector<std::string>{"name", "hurt"}));
  EXPECT_EQ(records[1], (std::vector<std::string>{"box, \"big\"", "3"}));
  EXPECT_EQ(records[2], (std::vector<std::string>{"two\nlines", ""}));
}

TEST(ParseCsv, ALastLineWithoutItsBreakIsARecord) {
  EXPECT_EQ(parse_csv("a,b\n1,2"), (std::vector<std::vector<std::string>>{{"a", "b"}, {"1", "2"}}));
  EXPECT_TRUE(parse_csv("").empty());
}

}  // namespace
}  // namespace groundhog::io
