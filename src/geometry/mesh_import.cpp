#include "geometry/mesh_import.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "common/error.h"
#include "geometry/gmsh_reader.h"
#include "geometry/surface_extraction.h"
#include "geometry/tet_mesh_measures.h"
#include "geometry/text_lines.h"
#include "geometry/vtu_reader.h"

namespace filosim {

TetMesh import_tet_mesh(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".msh") return checked_tet_mesh(read_gmsh(file), file);
  if (ext == ".vtu") return checked_tet_mesh(read_vtu(file), file);
  throw InputError(file_location(file.string()),
                   "unknown mesh format \"" + ext + "\": expected a Gmsh .msh or a VTK .vtu file");
}

namespace {

constexpr std::size_t kMaxListed = 10;

// Inverted and degenerate tetrahedra, at most kMaxListed of them, each at its line.
void check_volumes(const RawTetMesh& raw, const std::filesystem::path& file) {
  std::vector<Diagnostic> problems;
  std::size_t count = 0;
  for (std::size_t e = 0; e < raw.tets.size(); ++e) {
    const auto& t = raw.tets[e];
    const Vec3 a = raw.points.col(t[0]), b = raw.points.col(t[1]), c = raw.points.col(t[2]),
               d = raw.points.col(t[3]);
    const double longest =
        std::sqrt(std::max({(b - a).squaredNorm(), (c - a).squaredNorm(), (d - a).squaredNorm(),
                            (c - b).squaredNorm(), (d - b).squaredNorm(), (d - c).squaredNorm()}));
    const double v = signed_tet_volume(a, b, c, d);
    std::string what;
    if (!(std::abs(v) > 1e-12 * longest * longest * longest)) {
      what = " is degenerate (volume " + std::to_string(v) + " µm³)";
    } else if (v < 0) {
      what = " is inverted (negative volume: its nodes are ordered clockwise)";
    } else {
      continue;
    }
    if (++count <= kMaxListed) {
      problems.push_back({file_location(file.string(), raw.tet_lines[e]),
                          "tetrahedron " + raw.tet_names[e] + what});
    }
  }
  if (count > kMaxListed) {
    problems.push_back(
        {file_location(file.string()),
         "and " + std::to_string(count - kMaxListed) + " more inverted or degenerate tetrahedra"});
  }
  if (!problems.empty()) throw InputError(problems);
}

}  // namespace

TetMesh checked_tet_mesh(const RawTetMesh& raw, const std::filesystem::path& file) {
  if (raw.tets.empty())
    throw InputError(file_location(file.string()), "the mesh has no tetrahedra");
  check_volumes(raw, file);
  TetMesh all;
  all.rest_positions = raw.points;
  all.tets.resize(4, static_cast<Eigen::Index>(raw.tets.size()));
  for (std::size_t e = 0; e < raw.tets.size(); ++e)
    all.tets.col(static_cast<Eigen::Index>(e)) = raw.tets[e];
  // The boundary check runs on the file's numbering, so messages name the file's nodes.
  const std::string defect = boundary_defect(all, extract_surface(all), [&](int v) {
    return raw.point_names[static_cast<std::size_t>(v)];
  });
  if (!defect.empty()) {
    throw InputError(file_location(file.string()),
                     "the mesh's boundary is not a closed manifold surface: " + defect);
  }
  // Drop unused points, keeping the file's order otherwise.
  std::vector<int> index(static_cast<std::size_t>(raw.points.cols()), -1);
  for (Eigen::Index e = 0; e < all.tets.cols(); ++e) {
    for (int i = 0; i < 4; ++i) index[static_cast<std::size_t>(all.tets(i, e))] = 0;
  }
  int next = 0;
  for (int& i : index) {
    if (i == 0) i = next++;
  }
  TetMesh mesh;
  mesh.rest_positions.resize(3, next);
  for (std::size_t p = 0; p < index.size(); ++p) {
    if (index[p] >= 0)
      mesh.rest_positions.col(index[p]) = raw.points.col(static_cast<Eigen::Index>(p));
  }
  mesh.tets = all.tets.unaryExpr([&](int v) { return index[static_cast<std::size_t>(v)]; });
  return mesh;
}

}  // namespace filosim
