#include "geometry/cell_body.h"

#include <cstdio>
#include <numbers>
#include <string>

#include "common/log.h"
#include "geometry/body_shape.h"
#include "geometry/mesh_implicit.h"
#include "geometry/mesh_import.h"
#include "geometry/mesh_quality.h"
#include "geometry/surface_extraction.h"
#include "geometry/tet_mesh_measures.h"

namespace filosim {

RandomStream cell_stream(const Scene& scene, const CellSpec& cell) {
  return RandomStream(scene.info.seed).child("cell", static_cast<std::uint64_t>(cell.label));
}

SourceLocation cell_location(const CellSpec& cell) {
  SourceLocation where = cell.where;
  if (where.file.empty() && where.key_path.empty()) {
    where.key_path = "cell[" + std::to_string(cell.label) + "]";
  }
  return where;
}

std::string cell_title(const CellSpec& cell) {
  std::string t = "cell " + std::to_string(cell.label);
  if (!cell.name.empty()) t += " '" + cell.name + "'";
  return t;
}

namespace {

// Generated meshes follow the curved surface within this fraction of the mesh size (CGAL's
// facet distance); 1/20 keeps the volume of a smooth ellipsoid within ~1 % at the default size.
constexpr double kFacetDistanceFraction = 0.05;

void check_generated_spec(const CellSpec& cell) {
  const BodySpec& b = cell.body;
  std::string problem;
  if (!(b.radii_um.minCoeff() > 0)) {
    problem = "body.radii must be positive";
  } else if (!(b.mesh_size_um > 0)) {
    problem = "body.mesh_size must be positive";
  } else if (!(b.roughness_amplitude_um >= 0 && b.roughness_amplitude_um < b.radii_um.minCoeff())) {
    problem = "body.roughness.amplitude (" + std::to_string(b.roughness_amplitude_um) +
              " µm) must be at least 0 and smaller than the smallest semi-axis (" +
              std::to_string(b.radii_um.minCoeff()) + " µm)";
  } else if (!(b.roughness_scale_um > 0)) {
    problem = "body.roughness.scale must be positive";
  }
  if (!problem.empty()) throw InputError(cell_location(cell), cell_title(cell) + ": " + problem);
}

}  // namespace

TetMesh generated_body_mesh(const Scene& scene, const CellSpec& cell) {
  check_generated_spec(cell);
  const RandomStream stream = cell_stream(scene, cell);
  const RadialBody body(cell.body, stream.child("roughness"));
  ImplicitMeshSettings s;
  s.mesh_size_um = cell.body.mesh_size_um;
  s.facet_distance_um = kFacetDistanceFraction * cell.body.mesh_size_um;
  s.center_um = body.center();
  s.bounding_radius_um = 1.05 * body.bounding_radius();
  s.seed = static_cast<std::uint32_t>(stream.child("mesher").next_u64() >> 32);
  return mesh_implicit([&body](const Vec3& p) { return body.level(p); }, s);
}

namespace {

TetMesh imported_mesh(const CellSpec& cell) {
  TetMesh mesh;
  try {
    mesh = import_tet_mesh(cell.body.file);
  } catch (const InputError& e) {
    std::vector<Diagnostic> d = e.diagnostics();
    d.push_back({cell_location(cell),
                 cell_title(cell) + ": cannot use body.file \"" + cell.body.file + "\""});
    throw InputError(d);
  }
  const Vec3 centroid = mesh_centroid(mesh);
  const Mat3 r = body_rotation(cell.body.orientation_rad);
  for (Eigen::Index i = 0; i < mesh.node_count(); ++i) {
    mesh.rest_positions.col(i) = cell.body.center_um + r * (mesh.rest_positions.col(i) - centroid);
  }
  return mesh;
}

// A mesh much coarser than the body's curvature cuts its caps off: the body the run simulates
// and images is then visibly smaller than the one the scene asks for.
constexpr double kLostVolumeWarning = 0.05;

void warn_about_lost_volume(const CellSpec& cell, const CellGeometry& g) {
  const double asked = 4.0 / 3.0 * std::numbers::pi * cell.body.radii_um.prod();
  const double lost = 1.0 - g.rest_volume_um3 / asked;
  if (!(lost > kLostVolumeWarning)) return;
  char text[200];
  std::snprintf(text, sizeof(text),
                ": the mesh (%d tetrahedra at mesh_size %.3g µm) has %.0f %% less volume than "
                "the body asked for (%.3g of %.3g µm³); a smaller mesh_size follows the surface "
                "closer",
                static_cast<int>(g.mesh.tet_count()), cell.body.mesh_size_um, 100.0 * lost,
                g.rest_volume_um3, asked);
  log_warning(format_diagnostic({cell_location(cell), cell_title(cell) + text}));
}

TetMesh centred(TetMesh mesh, const Vec3& center) {
  const Vec3 shift = center - mesh_centroid(mesh);
  mesh.rest_positions.colwise() += shift;
  return mesh;
}

}  // namespace

CellGeometry build_cell_body(const Scene& scene, const CellSpec& cell) {
  CellGeometry g;
  g.label = cell.label;
  g.mesh = cell.body.shape == BodyShape::mesh
               ? imported_mesh(cell)
               : centred(generated_body_mesh(scene, cell), cell.body.center_um);
  g.surface = extract_surface(g.mesh);
  if (cell.body.shape != BodyShape::mesh) {
    // Imported meshes were checked on reading; a generated one should never fail this.
    const std::string defect = boundary_defect(g.mesh, g.surface);
    if (!defect.empty()) {
      throw NumericalError(cell_title(cell) +
                           ": the generated mesh's boundary is not manifold: " + defect);
    }
  }
  g.rest_volume_um3 = mesh_volume(g.mesh);
  if (cell.body.shape != BodyShape::mesh) warn_about_lost_volume(cell, g);
  g.rest_centroid_um = mesh_centroid(g.mesh);
  g.quality = mesh_quality(g.mesh);
  return g;
}

}  // namespace filosim
