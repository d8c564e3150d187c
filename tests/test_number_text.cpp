// The one rule for numbers in text (core/number_text.h) that options, sweep ranges and sweep files
// share: the whole text is the number, or there is none.
#include "core/number_text.h"

#include <catch2/catch.hpp>

#include <cmath>

using rotorad::parse_number_text;

TEST_CASE("a number is the whole text", "[number_text]") {
  CHECK(parse_number_text("1.5") == 1.5);
  CHECK(parse_number_text("-2e3") == -2000.0);
  CHECK_FALSE(parse_number_text(""));
  CHECK_FALSE(parse_number_text("1.5x"));
  CHECK_FALSE(parse_number_text("1.5 "));
  CHECK_FALSE(parse_number_text("kt"));
  CHECK_FALSE(parse_number_text("1e400"));  // out of range is no number, not infinity
  // inf and nan are numbers to strtod; callers that need a finite value check it
  REQUIRE(parse_number_text("inf"));
  CHECK(std::isinf(*parse_number_text("inf")));
  CHECK(std::isnan(*parse_number_text("nan")));
}

TEST_CASE("numbers are decimal: hexadecimal text is not a number", "[number_text]") {
  CHECK_FALSE(rotorad::parse_number_text("0x10").has_value());  // strtod reads 16
  CHECK_FALSE(rotorad::parse_number_text("-0X1p4").has_value());
  CHECK(rotorad::parse_number_text("1e3") == 1000.0);
  CHECK(rotorad::parse_number_text("10") == 10.0);
}
