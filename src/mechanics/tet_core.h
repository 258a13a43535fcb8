#pragma once
// The kinematic core of a cell body (docs/scene-format.md, trajectory.core_radius): the nodes near
// the rest centroid, which are driven rigidly along the trajectory and eliminated from the
// body's system, so that no rigid mode is left in it (docs/architecture.md, "Drivers").
#include <vector>

#include "common/types.h"
#include "geometry/tet_mesh.h"

namespace filosim {

/// The volume-weighted centroid of the mesh at rest [µm].
Vec3 tet_mesh_centroid(const TetMesh& mesh);

/// The nodes within core_radius_um (>= 0) of the rest centroid, together with the four nodes
/// of the tetrahedron containing it (if the centroid lies outside the mesh, of the tetrahedron
/// it is least outside of). Ascending, without repeats.
std::vector<Eigen::Index> select_core_nodes(const TetMesh& mesh, double core_radius_um);

}  // namespace filosim
