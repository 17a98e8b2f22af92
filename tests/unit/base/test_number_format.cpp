// The one number format of every scene value.
#include <cmath>
#include <stdexcept>

#include "keyframe/base/number_format.hpp"
#include "test_support.hpp"

namespace keyframe {
namespace {

TEST(FormatNumber, FixedPrecisionWithoutTrailingZeros) {
  EXPECT_EQ(format_number(0.5), "0.5");
  EXPECT_EQ(format_number(2), "2");
  EXPECT_EQ(format_number(-0.125), "-0.125");
  EXPECT_EQ(format_number(1e6), "1000000");
  EXPECT_EQ(format_number(1.0 / 3.0), "0.3333333333");
  EXPECT_EQ(format_number(2.0 / 3.0), "0.6666666667");
  EXPECT_EQ(format_number(123456.75), "123456.75");
  EXPECT_EQ(format_number(1e-12), "0");
}

TEST(FormatNumber, NeverWritesMinusZero) {
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(format_number(-1e-12), "0");
  EXPECT_EQ(format_number(-4e-11), "0");
  EXPECT_EQ(format_number(-6e-11), "-0.0000000001");
}

TEST(FormatNumber, RefusesNonFiniteValues) {
  EXPECT_THROW(format_number(std::nan("")), std::logic_error);
  EXPECT_THROW(format_number(INFINITY), std::logic_error);
  EXPECT_THROW(format_number(-INFINITY), std::logic_error);
}

TEST(FormatNumber, VectorsOfThreeAndTwo) {
  std::string out = "v ";
  append_vector(out, {0.5, -0.0, 1.0 / 3.0});
  append_vector2(out, -0.4375, 2);
  EXPECT_EQ(out, "v <0.5, 0, 0.3333333333><-0.4375, 2>");
}

TEST(FormatNumber, HandlesTheLargestDoubles) {
  const std::string text = format_number(1.7976931348623157e308);
  EXPECT_EQ(text.size(), 309u);
  EXPECT_EQ(text.substr(0, 5), "17976");
}

}  // namespace
}  // namespace keyframe
