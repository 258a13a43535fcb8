#include <gtest/gtest.h>

#include "common/random.h"
#include "render/voxel_integration.h"

namespace filosim {
namespace {

TEST(VoxelIntegration, EachOutputVoxelIsTheSumOfItsBlock) {
  const Vec3i o(2, 3, 4);
  Volume fine(Vec3i(6, 9, 8), Vec3(0.05, 0.1, 0.25), Vec3(1, 2, 3));
  RandomStream rng = RandomStream(4).child("integration");
  for (float& x : fine.values()) x = static_cast<float>(rng.uniform(0, 10));
  const Volume out = integrate_over_output_voxels(fine, o);
  ASSERT_EQ(out.dims(), Vec3i(3, 3, 2));
  EXPECT_TRUE(out.voxel_size_um().isApprox(Vec3(0.1, 0.3, 1.0)));
  EXPECT_EQ(out.origin_um(), fine.origin_um());
  double total = 0.0;
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < 3; ++j) {
      for (int i = 0; i < 3; ++i) {
        double block = 0.0;
        for (int c = 0; c < o.z(); ++c) {
          for (int b = 0; b < o.y(); ++b) {
            for (int a = 0; a < o.x(); ++a) block += fine(i * 2 + a, j * 3 + b, k * 4 + c);
          }
        }
        EXPECT_NEAR(out(i, j, k), block, 1e-5 * block);
        total += out(i, j, k);
      }
    }
  }
  EXPECT_NEAR(total, volume_sum(fine), 1e-5 * total);
  // The output voxel covers the same world box as its block.
  EXPECT_TRUE(out.voxel_center_um(1, 1, 1).isApprox(
      0.5 * (fine.voxel_center_um(2, 3, 4) + fine.voxel_center_um(3, 5, 7))));
}

TEST(VoxelIntegration, RejectsDimsThatAreNotMultiples) {
  Volume fine(Vec3i(5, 4, 4));
  EXPECT_THROW(integrate_over_output_voxels(fine, Vec3i(2, 2, 2)), std::invalid_argument);
  EXPECT_THROW(integrate_over_output_voxels(fine, Vec3i(0, 1, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace filosim
