#pragma once
// Gmsh's MSH file format, version 4.1, ASCII (the Gmsh reference manual, "MSH file format").
#include <filesystem>

#include "geometry/mesh_import.h"

namespace filosim {

/// The nodes and 4-node tetrahedra of a .msh file. Elements of dimension below 3 (points,
/// lines, triangles: Gmsh's boundary annotations) are skipped; any other volume element is an
/// error, as are binary files, other format versions and references to unknown nodes. Throws
/// InputError with the file and line.
RawTetMesh read_gmsh(const std::filesystem::path& file);

}  // namespace filosim
