#pragma once
// Tetrahedral meshes from files (docs/scene-format.md, body.shape = "mesh"): Gmsh .msh (format 4.1,
// ASCII) and VTK .vtu (ASCII, inline base64 binary, appended raw or base64; uncompressed).
#include <filesystem>
#include <string>
#include <vector>

#include "common/types.h"
#include "geometry/tet_mesh.h"

namespace filosim {

/// A mesh as read, before checks: what the readers give.
struct RawTetMesh {
  Mat3X points;                          ///< 3×n [µm]
  std::vector<Eigen::Vector4i> tets;     ///< indices into points' columns
  std::vector<std::string> tet_names;    ///< per tet, for messages ("element 12", "cell 7")
  std::vector<int> tet_lines;            ///< per tet, its line in the file (0: unknown)
  std::vector<std::string> point_names;  ///< per point, for messages ("node 5", "point 4")
};

/// Reads `file` by its extension (.msh or .vtu) and checks it with checked_tet_mesh. Throws
/// InputError naming the file, and the line where it applies.
TetMesh import_tet_mesh(const std::filesystem::path& file);

/// The checks every imported mesh passes: at least one tetrahedron, none inverted (negative
/// volume: VTK and Gmsh order a tetrahedron's nodes so that its volume is positive) or
/// degenerate (volume below 1e-12 of its longest edge cubed), and a boundary that is a closed
/// 2-manifold. Points that no tetrahedron uses are dropped (numbering kept otherwise). Throws
/// InputError naming `file`, the offending elements and their lines (at most 10 of them).
TetMesh checked_tet_mesh(const RawTetMesh& raw, const std::filesystem::path& file);

}  // namespace filosim
