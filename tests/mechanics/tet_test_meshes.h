#pragma once
// Tetrahedral meshes for the mechanics tests, built here because the CGAL mesher is another
// module: boxes of cubes split into six tetrahedra each (Kuhn/Freudenthal, conforming), a ball
// made from a cube grid mapped radially onto the sphere, and single tetrahedra.
#include "common/random.h"
#include "geometry/tet_mesh.h"

namespace filosim::test {

/// An nx×ny×nz grid of cells over [0, size.x]×[0, size.y]×[0, size.z], six tets per cell.
TetMesh box_mesh(int nx, int ny, int nz, const Vec3& size_um);

/// A ball of the given radius around center: the cube [−1, 1]³ with 2n cells per side, each
/// shell ‖p‖∞ = const mapped onto the sphere of radius ‖p‖∞ · radius, so the boundary is on the
/// sphere. (2n + 1)³ nodes, cell size about radius / n.
TetMesh ball_mesh(int n, double radius_um, const Vec3& center_um = Vec3::Zero());

/// The ball stretched to an ellipsoid with these semi-axes.
TetMesh ellipsoid_mesh(int n, const Vec3& radii_um, const Vec3& center_um = Vec3::Zero());

/// Moves the nodes not on the mesh boundary by up to `fraction` of `spacing_um` per axis (so
/// the mesh is irregular), keeping every tetrahedron positive.
void jitter_interior(TetMesh& mesh, double spacing_um, double fraction, RandomStream& random);

/// Nodes on the boundary surface (those of faces that belong to one tetrahedron only).
std::vector<Eigen::Index> boundary_nodes(const TetMesh& mesh);

/// Total rest volume [µm³].
double mesh_volume(const TetMesh& mesh);

}  // namespace filosim::test
