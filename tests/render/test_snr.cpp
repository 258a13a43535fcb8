#include <gtest/gtest.h>

#include <cmath>

#include "render/snr.h"

namespace filosim {
namespace {

TEST(CtcSnr, DefinitionOnAKnownImage) {
  // Background 10 and 14 alternating (mean 12, std 2); foreground 20 and 22 (mean 21).
  VolumeU16 image(Vec3i(4, 2, 1)), mask(Vec3i(4, 2, 1));
  const std::uint16_t values[] = {10, 14, 10, 14, 20, 22, 10, 14};
  const std::uint16_t labels[] = {0, 0, 0, 0, 1, 2, 0, 0};
  for (int n = 0; n < 8; ++n) {
    image[static_cast<std::size_t>(n)] = values[n];
    mask[static_cast<std::size_t>(n)] = labels[n];
  }
  ASSERT_TRUE(ctc_snr(image, mask).has_value());
  EXPECT_DOUBLE_EQ(*ctc_snr(image, mask), 9.0 / 2.0);
  Volume as_float(Vec3i(4, 2, 1));
  for (std::size_t n = 0; n < 8; ++n) as_float[n] = image[n];
  EXPECT_DOUBLE_EQ(*ctc_snr(as_float, mask), 4.5);
}

TEST(CtcSnr, UndefinedCases) {
  VolumeU16 image(Vec3i(2, 2, 1), Vec3::Ones(), Vec3::Zero(), 5);
  VolumeU16 mask(Vec3i(2, 2, 1));
  EXPECT_FALSE(ctc_snr(image, mask).has_value());  // no foreground
  mask[0] = 1;
  EXPECT_FALSE(ctc_snr(image, mask).has_value());  // flat background
  VolumeU16 wrong(Vec3i(3, 2, 1));
  EXPECT_THROW(ctc_snr(image, wrong), std::invalid_argument);
}

}  // namespace
}  // namespace filosim
