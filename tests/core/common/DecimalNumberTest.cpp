// The text files' numbers: what from_chars reads, a leading '+', and values beyond double's
// range both ways (libstdc++ reports underflow and overflow alike), against the values written.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/DecimalNumber.hpp"

namespace weldcell {
namespace decimal_number_test {

double read(std::string_view w) {
  double v = 12345.0;
  EXPECT_TRUE(parseDecimal(w, v)) << w;
  return v;
}

TEST(DecimalNumber, ReadsWhatIsWritten) {
  EXPECT_EQ(read("1.5"), 1.5);
  EXPECT_EQ(read("-0.25e2"), -25.0);
  EXPECT_EQ(read("+3"), 3.0);
  EXPECT_EQ(read("7E-3"), 7e-3);
  EXPECT_EQ(read("2.2250738585072014e-308"), std::numeric_limits<double>::min());
  EXPECT_TRUE(std::isinf(read("inf")));
  EXPECT_TRUE(std::isnan(read("nan")));
}

TEST(DecimalNumber, BeyondTheRangeIsInfinityBelowItZero) {
  EXPECT_EQ(read("1e999"), std::numeric_limits<double>::infinity());
  EXPECT_EQ(read("-1e999"), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(read("123456789e400"), std::numeric_limits<double>::infinity());
  EXPECT_EQ(read("1e-400"), 0.0);
  const double negativeZero = read("-1.5e-400");
  EXPECT_EQ(negativeZero, 0.0);
  EXPECT_TRUE(std::signbit(negativeZero));
  EXPECT_EQ(read("0.000001e-399"), 0.0);
  EXPECT_EQ(read("100000e-310"), 1e-305);
  EXPECT_EQ(read("1e-99999999999999999999999"), 0.0) << "a huge exponent saturates";
  EXPECT_EQ(read("1e+99999999999999999999999"), std::numeric_limits<double>::infinity());
}

TEST(DecimalNumber, RefusesWhatIsNotANumberWhole) {
  double v = 0;
  for (const std::string_view w : {"", "+", "+-1", "++1", "1.5x", "x", "1e", "--1", " 1", "1 "})
    EXPECT_FALSE(parseDecimal(w, v)) << "'" << w << "'";
}

TEST(DecimalNumber, MagnitudeIsTheLeadingDigitsPowerOfTen) {
  EXPECT_EQ(decimalMagnitude("123.4"), 2);
  EXPECT_EQ(decimalMagnitude("0.0012"), -3);
  EXPECT_EQ(decimalMagnitude("-00.5"), -1);
  EXPECT_EQ(decimalMagnitude("1.5e-400"), -400);
  EXPECT_EQ(decimalMagnitude("9e3"), 3);
}

}  // namespace decimal_number_test
}  // namespace weldcell
