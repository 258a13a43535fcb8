#pragma once
// A reader for the VTK XML files the pipeline exports (io/vtk_xml.h writes them): one Piece of
// an UnstructuredGrid (.vtu) or of a PolyData with lines (.vtp), DataArrays in format "ascii"
// or "binary" (inline base64 with a UInt32 or UInt64 byte-count header), little-endian,
// uncompressed. It shares no code with the writer or with geometry/vtu_reader.h, so reading
// the meshes back checks the files themselves.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "common/types.h"

namespace filosim::test {

struct VtkPiece {
  Mat3X points;                            ///< 3×n
  std::vector<std::vector<long>> cells;    ///< .vtu cells or .vtp lines: point indices each
  std::vector<int> cell_types;             ///< .vtu: VTK cell type per cell (10 = tetrahedron)
  std::map<std::string, MatX> point_data;  ///< components × n
  std::map<std::string, MatX> cell_data;   ///< components × cells
};

/// Reads a .vtu or .vtp file. Throws std::runtime_error naming the file for anything outside
/// the subset above.
VtkPiece read_vtk_piece(const std::filesystem::path& file);

}  // namespace filosim::test
