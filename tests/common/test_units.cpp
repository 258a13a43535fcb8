#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/units.h"

namespace filosim {
namespace {

double parse(const char* text, Dimension d) {
  std::string why;
  const auto v = parse_quantity(text, d, &why);
  EXPECT_TRUE(v.has_value()) << text << ": " << why;
  return v.value_or(NAN);
}

TEST(Units, ConvertToMicrometreSecondPiconewtonPascalMilligram) {
  EXPECT_DOUBLE_EQ(parse("0.126 um", Dimension::length), 0.126);
  EXPECT_DOUBLE_EQ(parse("0.126 \u00b5m", Dimension::length), 0.126);
  EXPECT_DOUBLE_EQ(parse("510 nm", Dimension::length), 0.51);
  EXPECT_DOUBLE_EQ(parse("2 mm", Dimension::length), 2000.0);
  EXPECT_DOUBLE_EQ(parse("2 min", Dimension::time), 120.0);
  EXPECT_DOUBLE_EQ(parse("10 ms", Dimension::time), 0.01);
  EXPECT_DOUBLE_EQ(parse("150 pN", Dimension::force), 150.0);
  EXPECT_DOUBLE_EQ(parse("1 uN", Dimension::force), 1e6);
  EXPECT_DOUBLE_EQ(parse("10 kPa", Dimension::pressure), 1e4);
  EXPECT_DOUBLE_EQ(parse("1000 kg/m^3", Dimension::density), 1e-9);
  EXPECT_DOUBLE_EQ(parse("1 g/cm^3", Dimension::density), 1e-9);
  EXPECT_DOUBLE_EQ(parse("180 deg", Dimension::angle), std::numbers::pi);
  EXPECT_DOUBLE_EQ(parse("0.1 1/s", Dimension::rate), 0.1);
  EXPECT_DOUBLE_EQ(parse("1 g", Dimension::mass), 1000.0);
  EXPECT_DOUBLE_EQ(parse("-3e-2 um", Dimension::length), -0.03);
  EXPECT_DOUBLE_EQ(parse("+3 um", Dimension::length), 3.0);
}

TEST(Units, ForceUnitIsConsistentWithMassLengthTime) {
  // 1 N = 1 kg m / s^2 = 1e6 mg * 1e6 um / s^2, and 1 N is 1e12 pN: so pN = mg um / s^2.
  EXPECT_DOUBLE_EQ(parse("1 N", Dimension::force), parse("1 kg", Dimension::mass) * 1e6);
}

TEST(Units, RejectsWrongDimensionUnknownUnitsAndJunk) {
  std::string why;
  EXPECT_FALSE(parse_quantity("2 kg", Dimension::length, &why));
  EXPECT_NE(why.find("mass"), std::string::npos) << why;
  EXPECT_FALSE(parse_quantity("2 furlongs", Dimension::length, &why));
  EXPECT_NE(why.find("unknown unit"), std::string::npos) << why;
  EXPECT_FALSE(parse_quantity("2", Dimension::length, &why));
  EXPECT_NE(why.find("no unit"), std::string::npos) << why;
  EXPECT_FALSE(parse_quantity("um", Dimension::length, &why));
  EXPECT_FALSE(parse_quantity("nan um", Dimension::length, &why));
  EXPECT_FALSE(parse_quantity("inf um", Dimension::length, &why));
}

TEST(Units, FormattedQuantitiesReadBackExactly) {
  for (double v : {0.1, 1.0 / 3.0, 1e-9, 123456.789, -2.5e-300}) {
    const std::string text = format_quantity(v, Dimension::length);
    std::string why;
    EXPECT_EQ(parse_quantity(text, Dimension::length, &why).value(), v) << text;
  }
}

}  // namespace
}  // namespace filosim
