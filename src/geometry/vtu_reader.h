#pragma once
// VTK's XML unstructured grid (.vtu), the subset that tetrahedral meshes need: one Piece,
// Points and Cells as DataArrays in format "ascii", "binary" (inline base64) or "appended"
// (AppendedData encoding "raw" or "base64"), header_type UInt32 or UInt64, either byte order.
#include <filesystem>

#include "geometry/mesh_import.h"

namespace filosim {

/// The points and tetrahedra (VTK_TETRA, type 10) of a .vtu file. Cells of dimension below 3
/// are skipped; any other volume cell is an error, as are compressed data (a `compressor`
/// attribute), several pieces and malformed arrays. Throws InputError with the file and line.
RawTetMesh read_vtu(const std::filesystem::path& file);

}  // namespace filosim
