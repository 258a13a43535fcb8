#include <gtest/gtest.h>

#include "scene/suggest.h"

namespace filosim {
namespace {

TEST(Suggest, EditDistance) {
  EXPECT_EQ(edit_distance("radius", "radius"), 0u);
  EXPECT_EQ(edit_distance("radus", "radius"), 1u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
}

TEST(Suggest, NearestOnlyWhenPlausible) {
  const std::vector<std::string> keys = {"radius", "radii", "center", "shape"};
  EXPECT_EQ(nearest("raduis", keys), "radius");
  EXPECT_EQ(nearest("centre", keys), "center");
  EXPECT_EQ(nearest("temperature", keys), "");
}

}  // namespace
}  // namespace filosim
