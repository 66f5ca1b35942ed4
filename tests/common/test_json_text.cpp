// The --json summaries must stay parseable whatever a task name or an error message contains.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "jump/json_text.h"

namespace jump {
namespace {

TEST(JsonText, EscapesQuotesBackslashesAndControlCharacters) {
  EXPECT_EQ(jsonString("plain"), "\"plain\"");
  EXPECT_EQ(jsonString("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(jsonString("line1\nline2\tend\r"), "\"line1\\nline2\\tend\\r\"");
  EXPECT_EQ(jsonString(std::string("bell\x07", 5)), "\"bell\\u0007\"");
}

TEST(JsonText, NumbersKeepTenDigitsAndNonFiniteBecomesNull) {
  EXPECT_EQ(jsonNumber(0.1234567891234), "0.1234567891");
  EXPECT_EQ(jsonNumber(-6.283185307179586), "-6.283185307");
  EXPECT_EQ(jsonNumber(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(jsonNumber(std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(jsonNumber(60000), "60000");
}

}  // namespace
}  // namespace jump
