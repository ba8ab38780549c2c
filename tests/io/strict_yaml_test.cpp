#include <functional>
#include <optional>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <groundhog/core/input_error.h>
#include <groundhog/io/strict_yaml.h>

namespace groundhog::io {
namespace {

using ::testing::StrEq;
using ::testing::ThrowsMessage;

StrictNode parse(const std::string& text) { return StrictNode::parse(text, "t.yaml"); }

// Reading the value of `key` in a one-key document with `read`.
std::function<void()> reading(const std::string& value, const std::function<void(const StrictNode&)>& read) {
  return [=] { read(parse("key: " + value + "\n")["key"]); };
}

// Throws an InputError with exactly this message.
auto Refused(const std::string& message) { return ThrowsMessage<InputError>(StrEq(message)); }

// A key nobody read is refused at its place, with the keys that were asked for.
TEST(StrictYaml, UnknownKeyNamesTheKnownKeys) {
  const StrictNode root = parse("name: a\nrobot:\n  radius: 0.2\n  sped: 1\n");
  EXPECT_EQ(root.get("name", std::string()), "a");
  const StrictNode robot = root["robot"];
  EXPECT_EQ(robot.get("radius", 0.0), 0.2);
  EXPECT_EQ(robot.get("speed", 0.5), 0.5);
  EXPECT_THAT([&] { robot.finish(); },
              Refused("t.yaml:4:3: robot.sped: unknown key (known keys: radius, speed)"));
  EXPECT_NO_THROW(root.finish());
}

// A key given twice is refused at its second place, naming the line of the first, in a nested mapping too.
TEST(StrictYaml, DuplicateKeyIsRefused) {
  EXPECT_THAT([] { parse("a: 1\nb: 2\na: 3\n").get("b", 0.0); },
              Refused("t.yaml:3:1: a: given twice (first on line 1)"));
  EXPECT_THAT([] { parse("list:\n  - {x: 1, x: 2}\n")["list"].items()[0]["x"]; },
              Refused("t.yaml:2:12: list[0].x: given twice (first on line 2)"));
}

// A mapping that is only finished, never asked for a key, still refuses a key given twice.
TEST(StrictYaml, FinishRefusesDuplicateKeys) {
  EXPECT_THAT([] { parse("a: 1\na: 1\n").finish(); },
              Refused("t.yaml:2:1: a: given twice (first on line 1)"));
}

// A key must be a plain name, not a list or a mapping.
TEST(StrictYaml, ComplexKeyIsRefused) {
  EXPECT_THAT([] { parse("m:\n  [a, b]: 1\n")["m"].has("a"); },
              Refused("t.yaml:2:3: m: a key must be a plain name, not a list"));
}

// A required key that is missing is named at its mapping's place.
TEST(StrictYaml, MissingRequiredKeyIsNamed) {
  EXPECT_THAT([] { parse("# a comment\nrobot:\n  mass: 5\n")["robot"]["radius"]; },
              Refused("t.yaml:3:3: robot: missing required key 'radius'"));
  EXPECT_THAT([] { parse("robot: {}\n")["world"]; }, Refused("t.yaml:1:1: missing required key 'world'"));
}

// Numbers must be finite, in every spelling YAML has for infinity and not-a-number.
TEST(StrictYaml, NonFiniteNumbersAreRefused) {
  const auto as_double = [](const StrictNode& node) { node.as_double(); };
  EXPECT_THAT(reading(".nan", as_double), Refused("t.yaml:1:6: key: must be a finite number, not .nan"));
  EXPECT_THAT(reading("-.inf", as_double), Refused("t.yaml:1:6: key: must be a finite number, not -.inf"));
  EXPECT_THAT(reading(".Inf", as_double), Refused("t.yaml:1:6: key: must be a finite number, not .Inf"));
  EXPECT_THAT(reading("big", as_double), Refused("t.yaml:1:6: key: must be a number, not 'big'"));
  EXPECT_THAT(reading("[1]", as_double), Refused("t.yaml:1:6: key: must be a number, not a list"));
}

// Ranges are closed unless said open, whole numbers have theirs, and positive means above zero.
TEST(StrictYaml, NumbersOutOfRangeAreRefused) {
  EXPECT_EQ(parse("key: 1\n")["key"].as_double(0.0, 1.0), 1.0);
  EXPECT_THAT(reading("1.5", [](const StrictNode& n) { n.as_double(0.0, 1.0); }),
              Refused("t.yaml:1:6: key: must be in [0, 1], not 1.5"));
  EXPECT_THAT(reading("0", [](const StrictNode& n) { n.as_double(0.0, 1.0, true); }),
              Refused("t.yaml:1:6: key: must be in (0, 1], not 0"));
  EXPECT_THAT(reading("0", [](const StrictNode& n) { n.as_positive(); }),
              Refused("t.yaml:1:6: key: must be > 0, not 0"));
  EXPECT_THAT(reading("11", [](const StrictNode& n) { n.as_int(1, 10); }),
              Refused("t.yaml:1:6: key: must be in 1..10, not 11"));
  EXPECT_THAT(reading("2.5", [](const StrictNode& n) { n.as_int(1, 10); }),
              Refused("t.yaml:1:6: key: must be a whole number, not '2.5'"));
}

// A flag is true or false, or 1 or 0; nothing else.
TEST(StrictYaml, FlagIsBoolOrZeroOrOne) {
  EXPECT_TRUE(parse("key: 1\n")["key"].as_flag());
  EXPECT_TRUE(parse("key: true\n")["key"].as_flag());
  EXPECT_FALSE(parse("key: 0\n")["key"].as_flag());
  EXPECT_FALSE(parse("key: false\n")["key"].as_flag());
  EXPECT_THAT(reading("2", [](const StrictNode& n) { n.as_flag(); }),
              Refused("t.yaml:1:6: key: must be 0, 1, true or false, not '2'"));
}

// A choice gives the value of its name and refuses any other, listing the names.
TEST(StrictYaml, ChoiceAmongNames) {
  const auto choose = [](const StrictNode& node) {
    return node.as_choice<int>({{"a", 1}, {"b", 2}, {"c", 3}});
  };
  EXPECT_EQ(choose(parse("key: b\n")["key"]), 2);
  EXPECT_THAT(reading("d", [&](const StrictNode& n) { choose(n); }),
              Refused("t.yaml:1:6: key: must be a, b or c, not 'd'"));
  EXPECT_THAT(reading("[a]", [&](const StrictNode& n) { choose(n); }),
              Refused("t.yaml:1:6: key: must be a, b or c, not a list"));
}

// A time of day is HH:MM or HH:MM:SS up to 24:00, in seconds since midnight.
TEST(StrictYaml, TimeOfDay) {
  EXPECT_EQ(parse("key: \"08:30\"\n")["key"].as_time_of_day(), 8 * 3600.0 + 30 * 60.0);
  EXPECT_EQ(parse("key: \"23:59:30\"\n")["key"].as_time_of_day(), 23 * 3600.0 + 59 * 60.0 + 30.0);
  EXPECT_EQ(parse("key: \"24:00\"\n")["key"].as_time_of_day(), 24 * 3600.0);
  EXPECT_THAT(reading("\"24:01\"", [](const StrictNode& n) { n.as_time_of_day(); }),
              Refused("t.yaml:1:6: key: must be a time of day between 00:00 and 24:00, not '24:01'"));
  EXPECT_THAT(reading("\"8:30\"", [](const StrictNode& n) { n.as_time_of_day(); }),
              Refused("t.yaml:1:6: key: must be a time of day HH:MM or HH:MM:SS, not '8:30'"));
  EXPECT_THAT(reading("\"12:60\"", [](const StrictNode& n) { n.as_time_of_day(); }),
              Refused("t.yaml:1:6: key: must be a time of day HH:MM or HH:MM:SS, not '12:60'"));
}

// A syntax error names the line and column where the parser stopped.
TEST(StrictYaml, SyntaxErrorHasItsPosition) {
  EXPECT_THAT([] { parse("robot:\n  start: [1, 1]\n   radius: 0.2\n"); },
              Refused("t.yaml:3:4: YAML syntax error: end of map not found"));
  EXPECT_THAT([] { parse("a: [1, 2\nb: 3\n"); },
              Refused("t.yaml:2:2: YAML syntax error: end of sequence flow not found (the '[' opened at 1:4 "
                      "is not closed)"));
}

// Where the parser stopped can be far from the mistake: a flow mapping or list left open says where it was
// opened, and a quote that swallowed its end where the quote was.
TEST(StrictYaml, SyntaxErrorSaysWhatWasLeftOpen) {
  EXPECT_THAT([] { parse("name: x\nrun: {start: {weekday: Mon, time: \"10:00}}\nseed: 1\n"); },
              Refused("t.yaml:4:1: YAML syntax error: end of map flow not found (the quote \" opened at 2:35 "
                      "is not closed)"));
  EXPECT_THAT([] { parse("name: x # it's {\nrun: {days: 1\nseed: 1\n"); },
              Refused("t.yaml:3:5: YAML syntax error: end of map flow not found (the '{' opened at 2:6 is "
                      "not closed)"));
}

// A second document in the text is refused at its start, not ignored.
TEST(StrictYaml, SecondDocumentIsRefused) {
  EXPECT_THAT(
      [] { parse("a: 1\n---\na: 2\n"); },
      Refused("t.yaml:2:1: a second YAML document (after '---' or '...'): a file holds one document"));
  EXPECT_NO_THROW(parse("---\na: 1\n...\n"));
}

// Nesting up to kMaxYamlDepth levels is read; one more is refused at the level that goes too deep.
TEST(StrictYaml, NestingIsLimited) {
  const auto nested = [](int depth) {
    return "a: " + std::string(depth - 1, '[') + std::string(depth - 1, ']');
  };
  EXPECT_NO_THROW(parse(nested(kMaxYamlDepth)));
  EXPECT_THAT([&] { parse(nested(kMaxYamlDepth + 1)); },
              Refused("t.yaml:1:" + std::to_string(4 + kMaxYamlDepth - 1) +
                      ": nested deeper than 100 mappings and lists, the most a file may have"));
}

// A number beyond a double's range is out of range, not "not a number"; so is one too near 0.
TEST(StrictYaml, HugeNumberIsOutOfRange) {
  const auto read = [](const StrictNode& n) { n.as_double(); };
  EXPECT_THAT(
      reading("1e309", read),
      Refused("t.yaml:1:6: key: out of range: 1e309 is beyond the largest number there is, about 1.8e308"));
  EXPECT_THAT(reading("-1e400", read), Refused("t.yaml:1:6: key: out of range: -1e400 is beyond the largest "
                                               "number there is, about 1.8e308"));
  EXPECT_THAT(reading("1e-400", read),
              Refused("t.yaml:1:6: key: out of range: 1e-400 is too near 0 to tell from 0"));
  EXPECT_THAT([] { parse("key: 99999999999999999999\n")["key"].as_int(0, 10); },
              Refused("t.yaml:1:6: key: must be in 0..10, not 99999999999999999999"));
}

// A leading + is a number's sign, as YAML has it.
TEST(StrictYaml, LeadingPlusIsANumber) {
  EXPECT_EQ(parse("key: +0.2\n")["key"].as_double(), 0.2);
  EXPECT_EQ(parse("key: +3\n")["key"].as_int(0, 10), 3);
  EXPECT_THAT(reading("+-1", [](const StrictNode& n) { n.as_double(); }),
              Refused("t.yaml:1:6: key: must be a number, not '+-1'"));
}

// A quoted number is text: refused where a number is expected, read where text is.
TEST(StrictYaml, QuotedNumberIsText) {
  EXPECT_THAT(
      reading("\"0.2\"", [](const StrictNode& n) { n.as_double(); }),
      Refused("t.yaml:1:6: key: must be a number, not the text \"0.2\" (write numbers without quotes)"));
  EXPECT_THAT(
      reading("'3'", [](const StrictNode& n) { n.as_int(0, 10); }),
      Refused("t.yaml:1:6: key: must be a whole number, not the text \"3\" (write numbers without quotes)"));
  EXPECT_EQ(parse("key: \"0.2\"\n")["key"].as_string(), "0.2");
}

// A time when something happens is within the day: 24:00 is refused there, and read as the end of a day.
TEST(StrictYaml, TimeInDayStopsBeforeMidnight) {
  EXPECT_EQ(parse("key: \"23:59:59\"\n")["key"].as_time_in_day(), 86399.0);
  EXPECT_EQ(parse("key: \"24:00\"\n")["key"].as_time_of_day(), 86400.0);
  EXPECT_THAT(
      reading("\"24:00\"", [](const StrictNode& n) { n.as_time_in_day(); }),
      Refused("t.yaml:1:6: key: must be a time of day from 00:00 to 23:59:59, not '24:00' (24:00 would "
              "be the next weekday's 00:00)"));
}

// A whole number of any size is held at the ends given, so that a later check can tell its own range;
// what is no whole number is still refused.
TEST(StrictYaml, ClampedWholeNumberHoldsAtItsEnds) {
  EXPECT_EQ(parse("key: 99999999999999999999\n")["key"].as_int_clamped(-5, 5), 5);
  EXPECT_EQ(parse("key: -99999999999999999999\n")["key"].as_int_clamped(-5, 5), -5);
  EXPECT_EQ(parse("key: 2147483648\n")["key"].as_int_clamped(-5, 5), 5);
  EXPECT_EQ(parse("key: 3\n")["key"].as_int_clamped(-5, 5), 3);
  EXPECT_THAT(reading("1.5", [](const StrictNode& n) { n.as_int_clamped(-5, 5); }),
              Refused("t.yaml:1:6: key: must be a whole number, not '1.5'"));
}

// A node an override gave is told at the override, without a line of the file, and so is all within it.
TEST(StrictYaml, GivenNodeIsToldAtItsLabel) {
  StrictNode root = parse("a: 1\nb: {c: 2}\n");
  YAML::Node tree = root.node();
  tree["b"]["c"] = YAML::Load("{d: x}");
  root.given_by(tree["b"]["c"], "--set b.c={d: x}");
  EXPECT_THAT([&] { root["b"]["c"]["d"].as_double(); },
              Refused("--set b.c={d: x}: b.c.d: must be a number, not 'x'"));
  EXPECT_THAT([&] { root["a"].as_bool(); }, Refused("t.yaml:1:4: a: must be true or false, not '1'"));
}

// The error says which override gave the part at fault, its path, and whether the fault is an unknown key
// there, so that whoever made the override can tell it at its own source; a fault in the file says none.
TEST(StrictYaml, ErrorInAGivenNodeSaysWhichOverrideGaveIt) {
  StrictNode root = parse("a: 1\nb: {c: 2}\n");
  YAML::Node tree = root.node();
  tree["b"]["c"] = YAML::Load("{d: x}");
  root.given_by(tree["b"]["c"], "--set b.c={d: x}");
  const auto given = [](const auto& read) -> std::optional<InputError::Given> {
    try {
      read();
    } catch (const InputError& e) {
      if (e.given() == nullptr) return std::nullopt;
      return *e.given();
    }
    ADD_FAILURE() << "not refused";
    return std::nullopt;
  };
  const auto value = given([&] { root["b"]["c"]["d"].as_double(); });
  ASSERT_TRUE(value.has_value());
  EXPECT_EQ(value->by, "--set b.c={d: x}");
  EXPECT_EQ(value->path, "b.c.d");
  EXPECT_FALSE(value->unknown_key);
  const auto key = given([&] { root["b"]["c"].finish(); });
  ASSERT_TRUE(key.has_value());
  EXPECT_EQ(key->path, "b.c.d");
  EXPECT_TRUE(key->unknown_key);
  EXPECT_FALSE(given([&] { root["a"].as_bool(); }).has_value());
}

}  // namespace
}  // namespace groundhog::io
