#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "render/illumination.h"

namespace filosim {
namespace {

TEST(Illumination, ParaboloidFromCentreToCorners) {
  const int nx = 40, ny = 30;
  const Vec3 voxel(0.1, 0.2, 1.0);
  const double falloff = 0.3;
  const Illumination field("paraboloid", falloff, nx, ny, voxel);
  // The frame is 4 µm × 6 µm; voxel centres sit half a voxel inside its corners.
  const auto expected = [&](int i, int j) {
    const double x = (i + 0.5) * 0.1 - 2.0, y = (j + 0.5) * 0.2 - 3.0;
    return 1.0 - falloff * (x * x + y * y) / (2.0 * 2.0 + 3.0 * 3.0);
  };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) EXPECT_NEAR(field.at(i, j), expected(i, j), 1e-6);
  }
  // Symmetric, brightest in the middle, 1 − falloff at the frame corners (extrapolated).
  EXPECT_FLOAT_EQ(field.at(0, 0), field.at(nx - 1, ny - 1));
  EXPECT_FLOAT_EQ(field.at(3, 5), field.at(nx - 4, ny - 6));
  EXPECT_NEAR(field.at(nx / 2, ny / 2), 1.0, 1e-3);
  EXPECT_NEAR(field.at(0, 0), 1.0 - falloff, 0.02);
  EXPECT_GT(field.at(0, 0), 1.0 - falloff);
}

TEST(Illumination, ZInvariantMultiplication) {
  const Illumination field("paraboloid", 0.5, 8, 6, Vec3(1, 1, 1));
  Volume v(Vec3i(8, 6, 4), Vec3::Ones(), Vec3::Zero(), 2.0f);
  field.apply(v);
  for (int k = 0; k < 4; ++k) {
    for (int j = 0; j < 6; ++j) {
      for (int i = 0; i < 8; ++i) EXPECT_FLOAT_EQ(v(i, j, k), 2.0f * field.at(i, j));
    }
  }
  Volume wrong(Vec3i(7, 6, 4));
  EXPECT_THROW(field.apply(wrong), std::invalid_argument);
}

TEST(Illumination, RejectsBadSettings) {
  EXPECT_THROW(Illumination("gaussian", 0.3, 4, 4, Vec3::Ones()), InputError);
  EXPECT_THROW(Illumination("paraboloid", 1.0, 4, 4, Vec3::Ones()), InputError);
  EXPECT_THROW(Illumination("paraboloid", -0.1, 4, 4, Vec3::Ones()), InputError);
  EXPECT_THROW(Illumination("paraboloid", std::nan(""), 4, 4, Vec3::Ones()), InputError);
}

}  // namespace
}  // namespace filosim
