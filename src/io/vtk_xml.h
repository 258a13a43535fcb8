#pragma once
// VTK XML writers (docs/outputs.md, "Meshes"): unstructured grids of tetrahedra (.vtu), polylines
// (.vtp) and the time collection that indexes them (.pvd), readable by ParaView and meshio.
// Arrays are plain Eigen data: io does not depend on the geometry. Every file is written
// atomically (io/atomic_file.h).
#include <filesystem>
#include <string>
#include <vector>

#include "common/types.h"

namespace filosim {

/// "ascii": decimal text, each double in the shortest form that reads back exactly;
/// "base64": VTK's inline binary format (a UInt64 byte count, then the little-endian values,
/// one base64 stream per array), about a third of the size of ascii.
enum class VtkEncoding { ascii, base64 };

/// One point-data or cell-data array.
struct VtkArray {
  std::string name;
  MatX values;           ///< components × count (one column per point or cell)
  bool integer = false;  ///< written as Int32 (labels, flags); values must be integers
};

/// A .vtu of tetrahedra (VTK_TETRA). points: 3×n [µm]; tets: 4×m indices into points, in
/// VTK's order (positive volume); point_data arrays have n columns, cell_data arrays m.
void write_vtu_tetrahedra(const std::filesystem::path& path, const Mat3X& points,
                          const Mat4Xi& tets, const std::vector<VtkArray>& point_data,
                          const std::vector<VtkArray>& cell_data,
                          VtkEncoding encoding = VtkEncoding::base64);

/// A .vtp of polylines over consecutive points: polyline i is the next line_sizes[i] points
/// (each >= 2; the sizes sum to points.cols()). point_data arrays have points.cols() columns.
void write_vtp_polylines(const std::filesystem::path& path, const Mat3X& points,
                         const std::vector<Eigen::Index>& line_sizes,
                         const std::vector<VtkArray>& point_data,
                         VtkEncoding encoding = VtkEncoding::base64);

/// One dataset of a collection: its time [s], its file relative to the .pvd, its part number.
struct PvdDataSet {
  double time_s = 0.0;
  std::string file;
  int part = 0;
};

/// A ParaView data collection (.pvd) listing `datasets` in the given order.
void write_pvd(const std::filesystem::path& path, const std::vector<PvdDataSet>& datasets);

/// Standard base64 (RFC 4648) with padding.
std::string base64_encode(const std::string& bytes);

}  // namespace filosim
