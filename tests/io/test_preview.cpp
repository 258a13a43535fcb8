#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/preview.h"

namespace filosim {
namespace {

TEST(Preview, ProjectionsAndSlicesPickTheRightVoxels) {
  const Vec3i d(3, 2, 4);
  std::vector<float> v(static_cast<std::size_t>(d.prod()), 0.0f);
  const auto at = [&](int i, int j, int k) -> float& { return v[(k * 2 + j) * 3 + i]; };
  at(1, 1, 2) = 5.0f;
  at(1, 1, 3) = 2.0f;
  at(2, 0, 0) = 7.0f;
  const Vec3 voxel(0.1, 0.1, 0.5);
  const Plane xy = max_projection(v, d, voxel, View::xy);
  ASSERT_EQ(xy.width, 3);
  ASSERT_EQ(xy.height, 2);
  EXPECT_EQ(xy.values[1 * 3 + 1], 5.0f);
  EXPECT_EQ(xy.values[0 * 3 + 2], 7.0f);
  const Plane xz = max_projection(v, d, voxel, View::xz);
  ASSERT_EQ(xz.height, 4);
  EXPECT_EQ(xz.values[2 * 3 + 1], 5.0f);
  EXPECT_DOUBLE_EQ(xz.pixel_height_um, 0.5);
  const Plane s = slice(v, d, voxel, View::xy, 3);
  EXPECT_EQ(s.values[1 * 3 + 1], 2.0f);
  const Plane front = label_projection(v, d, voxel, View::xy);
  EXPECT_EQ(front.values[1 * 3 + 1], 5.0f);  // the first non-zero along z, not the largest
}

TEST(Preview, SquarePixelsScaleBarAndColours) {
  RgbImage tall(10, 4);
  const RgbImage sq = square_pixels(tall, 0.1, 0.5);
  EXPECT_EQ(sq.width, 10);
  EXPECT_EQ(sq.height, 20);
  RgbImage canvas(200, 100);
  draw_scale_bar(canvas, 0.1, 5.0);
  int white = 0;
  const int y = 100 - 4 - 1;
  for (int x = 0; x < 200; ++x) white += canvas.at(x, y)[0] == 255;
  EXPECT_EQ(white, 50);  // 5 um at 0.1 um per pixel
  Plane labels;
  labels.width = 3;
  labels.height = 1;
  labels.values = {0, 1, 2};
  const RgbImage c = coloured_labels(labels);
  EXPECT_EQ(c.at(0, 0)[0] + c.at(0, 0)[1] + c.at(0, 0)[2], 0);
  EXPECT_NE(std::vector<int>(c.at(1, 0), c.at(1, 0) + 3),
            std::vector<int>(c.at(2, 0), c.at(2, 0) + 3));
}

TEST(Preview, WritesAPng) {
  const auto path = std::filesystem::temp_directory_path() / "filosim-preview" / "p.png";
  RgbImage img(4, 3, 128);
  write_png(path, img);
  std::ifstream in(path, std::ios::binary);
  char magic[8];
  in.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

}  // namespace
}  // namespace filosim
