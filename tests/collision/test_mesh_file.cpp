// The OBJ and STL readers: what they accept, and errors that name the file and line.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "collision/bullet_file.h"
#include "collision/mesh_file.h"
#include "common/error.h"

namespace filosim {
namespace {

// The message of the InputError `read` throws, or "" if it throws none.
template <class Read>
std::string error_of(const Read& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MeshFile, ObjPolygonsBecomeFansAndIndicesResolve) {
  std::istringstream obj(
      "# a unit square and a triangle\n"
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
      "vn 0 0 1\nvt 0 0\ng square\n"
      "f 1/1/1 2/1/1 3//1 4\n"
      "v 0 0 1\n"
      "f -1 1 2\n");
  const TriangleSoup soup = read_obj(obj, "square.obj");
  ASSERT_EQ(soup.vertices.size(), 5u);
  ASSERT_EQ(soup.triangles.size(), 3u);
  EXPECT_EQ(soup.triangles[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(soup.triangles[1], (std::array<int, 3>{0, 2, 3}));
  EXPECT_EQ(soup.triangles[2], (std::array<int, 3>{4, 0, 1}));
}

TEST(MeshFile, ObjErrorsNameFileAndLine) {
  const auto message = [](const std::string& text) {
    return error_of([&] {
      std::istringstream in(text);
      read_obj(in, "bad.obj", "obstacle[1].file");
    });
  };
  EXPECT_NE(message("v 0 0 0\nv 1 x 0\n").find("bad.obj:2"), std::string::npos);
  EXPECT_NE(message("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n").find("bad.obj:4"), std::string::npos);
  EXPECT_NE(message("v 0 0 0\nf 1 1\n").find("at least 3"), std::string::npos);
  EXPECT_NE(message("v 0 0 0\n").find("no triangle"), std::string::npos);
  EXPECT_NE(message("v 0 0 0\nv 1 x 0\n").find("obstacle[1].file"), std::string::npos);
}

TEST(MeshFile, AsciiStlAndItsErrors) {
  std::istringstream stl(
      "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
      "   vertex 0 1 0\n  endloop\n endfacet\nendsolid t\n");
  const TriangleSoup soup = read_stl(stl, "t.stl");
  ASSERT_EQ(soup.triangles.size(), 1u);
  EXPECT_EQ(soup.vertices[1], Vec3(1, 0, 0));
  const auto message = [](const std::string& text) {
    return error_of([&] {
      std::istringstream in(text);
      read_stl(in, "bad.stl");
    });
  };
  EXPECT_NE(message("solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n"
                    "   vertex 1 0 0\n  endloop\n endfacet\n")
                .find("bad.stl:7"),
            std::string::npos);
  EXPECT_NE(message("solid t\n facet normal 0 0 1\n   vertex 0 0 nan\n").find("bad.stl:3"),
            std::string::npos);
  EXPECT_NE(message("garbage").find("neither ASCII"), std::string::npos);
}

TEST(MeshFile, MissingFilesAndUnknownFormats) {
  EXPECT_NE(
      error_of([] { read_triangle_mesh("/nonexistent/box.obj"); }).find("/nonexistent/box.obj"),
      std::string::npos);
  EXPECT_NE(
      error_of([] { BulletFile("/nonexistent/world.bullet"); }).find("/nonexistent/world.bullet"),
      std::string::npos);
  const std::string ply = ::testing::TempDir() + "filosim_box.ply";
  std::ofstream(ply) << "ply\n";
  EXPECT_NE(error_of([&] { read_triangle_mesh(ply); }).find("unknown mesh format"),
            std::string::npos);
}

}  // namespace
}  // namespace filosim
