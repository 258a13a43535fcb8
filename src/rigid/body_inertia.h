#pragma once
// Mass properties of a tetrahedral body treated as one rigid body: volume, centroid and the
// inertia tensor of the union of its tetrahedra (uniform density), exact for the mesh.
#include "common/types.h"
#include "geometry/tet_mesh.h"

namespace filosim::rigid {

struct BodyInertia {
  double volume_um3 = 0.0;
  Vec3 centroid_um = Vec3::Zero();
  /// Principal axes (columns, a proper rotation) and the inertia about them per unit density
  /// [µm⁵]: multiply by a density [mg/µm³] for mg·µm².
  Mat3 principal_axes = Mat3::Identity();
  Vec3 principal_moments_um5 = Vec3::Zero();
};

/// Throws std::invalid_argument for a mesh without volume.
BodyInertia body_inertia(const TetMesh& mesh);

}  // namespace filosim::rigid
