// Gmsh .msh 4.1 import, and the errors for meshes that cannot make a cell body.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error.h"
#include "geometry/mesh_import.h"
#include "geometry/tet_mesh_measures.h"
#include "small_meshes.h"

namespace filosim {
namespace {

std::filesystem::path write_text(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::path(::testing::TempDir()) / ("filosim_import_" + name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// A .msh 4.1 file of `mesh` with node tags from 11, one tet per line, preceded by the
// lower-dimensional blocks Gmsh writes (a point, a line, a triangle) and an $Entities section.
std::string gmsh_text(const TetMesh& mesh, const std::string& version = "4.1 0 8",
                      const std::string& extra_block = "") {
  std::ostringstream s;
  s.precision(17);
  s << "$MeshFormat\n" << version << "\n$EndMeshFormat\n";
  s << "$Entities\n1 0 0 1\n1 0 0 0 0\n1 0 0 0 1 1 1 0 0\n$EndEntities\n";
  const auto n = mesh.node_count();
  s << "$Nodes\n1 " << n << " 11 " << 10 + n << "\n3 1 0 " << n << "\n";
  for (Eigen::Index i = 0; i < n; ++i) s << 11 + i << "\n";
  for (Eigen::Index i = 0; i < n; ++i) {
    s << mesh.rest_positions(0, i) << " " << mesh.rest_positions(1, i) << " "
      << mesh.rest_positions(2, i) << "\n";
  }
  s << "$EndNodes\n";
  const int blocks = 4 + (extra_block.empty() ? 0 : 1);
  s << "$Elements\n"
    << blocks << " " << mesh.tet_count() + 3 << " 1 " << mesh.tet_count() + 3 << "\n";
  s << "0 1 15 1\n1 11\n1 1 1 1\n2 11 12\n2 1 2 1\n3 11 12 13\n";
  s << extra_block;
  s << "3 1 4 " << mesh.tet_count() << "\n";
  for (Eigen::Index e = 0; e < mesh.tet_count(); ++e) {
    s << 100 + e;
    for (int i = 0; i < 4; ++i) s << " " << 11 + mesh.tets(i, e);
    s << "\n";
  }
  s << "$EndElements\n";
  return s.str();
}

// The line of the first occurrence of `needle` in `text`.
int line_containing(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

// Runs import_tet_mesh and returns the error (fails the test if there is none).
InputError import_error(const std::filesystem::path& path) {
  try {
    import_tet_mesh(path);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << path;
  return InputError(SourceLocation{}, "none");
}

TEST(GmshImport, ReadsTetrahedraAndSkipsBoundaryElements) {
  const TetMesh cube = test::kuhn_block(2, 0.5, Vec3(1, 0, 0));
  const TetMesh m = import_tet_mesh(write_text("cube.msh", gmsh_text(cube)));
  ASSERT_EQ(m.tet_count(), cube.tet_count());
  EXPECT_EQ(m.rest_positions, cube.rest_positions);  // 17 digits: exact
  EXPECT_EQ(m.tets, cube.tets);
  EXPECT_NEAR(mesh_volume(m), 1.0, 1e-12);
}

TEST(GmshImport, UnsupportedVersionsAndBinaryFiles) {
  const TetMesh cube = test::kuhn_cube();
  const auto v2 = import_error(write_text("v2.msh", gmsh_text(cube, "2.2 0 8")));
  EXPECT_EQ(v2.diagnostics()[0].where.line, 2);
  EXPECT_NE(std::string(v2.what()).find("version 2.2"), std::string::npos) << v2.what();
  EXPECT_NE(std::string(v2.what()).find("v2.msh"), std::string::npos) << v2.what();
  const auto binary = import_error(write_text("bin.msh", gmsh_text(cube, "4.1 1 8")));
  EXPECT_NE(std::string(binary.what()).find("binary"), std::string::npos) << binary.what();
  const auto missing =
      import_error(std::filesystem::path(::testing::TempDir()) / "no_such_mesh.msh");
  EXPECT_NE(std::string(missing.what()).find("no_such_mesh.msh: cannot open"), std::string::npos)
      << missing.what();
  const auto other = import_error(write_text("mesh.stl", "solid x\nendsolid x\n"));
  EXPECT_NE(std::string(other.what()).find("unknown mesh format"), std::string::npos)
      << other.what();
}

TEST(GmshImport, NonTetrahedralVolumeElementsAreRejected) {
  const std::string text =
      gmsh_text(test::kuhn_cube(), "4.1 0 8", "3 1 5 1\n200 11 12 13 14 15 16 17 18\n");
  const auto e = import_error(write_text("hex.msh", text));
  EXPECT_NE(std::string(e.what()).find("hexahedron"), std::string::npos) << e.what();
  EXPECT_EQ(e.diagnostics()[0].where.line, line_containing(text, "3 1 5 1"));
}

TEST(GmshImport, UnknownNodesAndInvertedOrDegenerateTetsNameTheLine) {
  const TetMesh cube = test::kuhn_cube();
  std::string text = gmsh_text(cube);
  std::string unknown = text;
  const auto at = unknown.find("\n102 ") + 1;
  unknown.replace(at, unknown.find('\n', at) - at, "102 11 12 13 99");
  const auto u = import_error(write_text("unknown.msh", unknown));
  EXPECT_NE(std::string(u.what()).find("node 99"), std::string::npos) << u.what();
  EXPECT_EQ(u.diagnostics()[0].where.line, line_containing(unknown, "102 11 12 13 99"));

  TetMesh inverted = cube;
  std::swap(inverted.tets(2, 3), inverted.tets(3, 3));
  text = gmsh_text(inverted);
  const auto i = import_error(write_text("inverted.msh", text));
  EXPECT_NE(std::string(i.what()).find("element 103 is inverted"), std::string::npos) << i.what();
  EXPECT_EQ(i.diagnostics()[0].where.line, line_containing(text, "\n103 ") + 1);

  TetMesh flat = cube;
  flat.rest_positions.col(7) = Vec3(0.5, 0.5, 0.0);  // the corner shared by all six onto z = 0
  const auto f = import_error(write_text("flat.msh", gmsh_text(flat)));
  EXPECT_NE(std::string(f.what()).find("degenerate"), std::string::npos) << f.what();
}

TEST(GmshImport, NonManifoldBoundaryIsRejected) {
  // Two cubes touching at one corner: every tet is fine, the boundary is pinched.
  const TetMesh a = test::kuhn_cube(), b = test::kuhn_cube(1.0, Vec3(1, 1, 1));
  TetMesh both;
  both.rest_positions.resize(3, 15);
  both.rest_positions << a.rest_positions, b.rest_positions.rightCols(7);
  both.tets.resize(4, 12);
  // b's node 0 is a's node 7; its other nodes follow a's.
  const Mat4Xi bt = b.tets.unaryExpr([](int v) { return v == 0 ? 7 : v + 7; });
  both.tets << a.tets, bt;
  const auto e = import_error(write_text("pinched.msh", gmsh_text(both)));
  EXPECT_NE(std::string(e.what()).find("not a closed manifold"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("node 18"), std::string::npos)
      << e.what();  // tag of a's corner 7
}

}  // namespace
}  // namespace filosim
