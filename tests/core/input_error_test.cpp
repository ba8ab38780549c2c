#include <string>

#include <gtest/gtest.h>

#include <groundhog/core/input_error.h>

namespace groundhog {
namespace {

using std::string_literals::operator""s;

// A NUL or another control byte read from a bad file is written \xNN, so that the message is printed whole;
// line breaks and tabs stay.
TEST(InputError, WritesControlBytesAsEscapes) {
  const InputError e = InputError::at("m.txt", 2, "rows is not a number: '10\0'"s);
  EXPECT_EQ(std::string(e.what()), "m.txt:2: rows is not a number: '10\\x00'");
  EXPECT_EQ(std::string(InputError("a\x1b[2Jb\tc\nd\x7f").what()), "a\\x1b[2Jb\tc\nd\\x7f");
  EXPECT_EQ(std::string(InputError("plain text").what()), "plain text");
}

}  // namespace
}  // namespace groundhog
