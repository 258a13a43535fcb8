#pragma once
// Tetrahedral meshing of a solid given by a level function, by CGAL's Mesh_3 (Delaunay
// refinement, then sliver perturbation and exudation). mesh_implicit.cpp is the only
// translation unit of filosim that includes CGAL: its headers stay out of every header.
#include <cstdint>
#include <functional>

#include "common/types.h"
#include "geometry/tet_mesh.h"

namespace filosim {

struct ImplicitMeshSettings {
  /// Target edge length of the tetrahedra and of the boundary triangles [µm], > 0.
  double mesh_size_um = 1.0;
  /// Largest distance between a boundary facet's circumcentre and the true surface [µm], > 0;
  /// this is what makes curved regions finer than mesh_size where they need it.
  double facet_distance_um = 0.05;
  /// A point inside the solid, and the radius of a ball about it that contains the solid.
  Vec3 center_um = Vec3::Zero();
  double bounding_radius_um = 1.0;
  /// Seeds CGAL's random generator (initial surface points, perturbation directions).
  std::uint32_t seed = 0;
};

/// Meshes { p : level(p) < 0 }, a connected solid whose boundary is a smooth closed surface.
/// Criteria: boundary facets with angles >= 25°, size <= mesh_size, distance <= facet_distance;
/// cells with radius–edge ratio <= 2 and size <= mesh_size; then sliver perturbation (towards
/// a smallest dihedral angle of 10°) and exudation (12°) without time limits, sequentially, so
/// the result depends only on the arguments: the same call gives a bit-identical mesh. The
/// perturber moves vertices without regard to the refinement criteria, so a few elements end
/// slightly outside them: radius–edge ratios up to ~2.2 on small bodies (a few elements
/// across), boundary triangle angles down to ~24°. Nodes and
/// tetrahedra are in a canonical order (see canonical_tet_mesh), tetrahedra positively oriented.
/// Throws NumericalError if CGAL produces no tetrahedra.
TetMesh mesh_implicit(const std::function<double(const Vec3&)>& level,
                      const ImplicitMeshSettings& settings);

}  // namespace filosim
