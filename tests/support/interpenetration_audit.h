#pragma once
// An independent geometric audit of interpenetration (issue 7): for one frame of exported
// meshes, the signed surface-to-surface distance between every pair of components of
// different cells: body against body (boundary triangles of the tetrahedra), filopodium against
// body (capsules of radius r around the exported centreline against the triangles) and
// filopodium against filopodium (capsule against capsule). Positive: the gap; negative: the
// penetration depth, i.e. minus the largest distance by which a point of one component lies
// inside the other (a point of one body inside another counts, wherever it is). It uses none
// of the solver's numbers.
//
// How: separated pairs (no surface crossing, no surface node of one inside the other) get
// their exact gap from the closest primitive pair. Interpenetrating pairs get their depth by
// branch and bound over the primitives involved: the signed distance to a body is 1-Lipschitz,
// so over a piece of radius ρ around a point where it is d it is at least d − ρ; pieces that
// cannot beat the deepest point found by more than `depth_tolerance_um` are dropped.
#include <limits>
#include <string>
#include <vector>

#include "common/types.h"

namespace filosim::test {

struct AuditBody {
  int cell = 0;  ///< label
  Mat3X nodes;   ///< 3×n [µm]
  Mat4Xi tets;   ///< 4×m indices into nodes
};

struct AuditChain {
  int cell = 0;   ///< label of the owning cell
  int label = 0;  ///< filopodium label
  double radius_um = 0.0;
  Mat3X nodes;  ///< 3×(k+1) centreline [µm]
};

struct AuditFrame {
  int index = 0;
  std::vector<AuditBody> bodies;
  std::vector<AuditChain> chains;
};

struct PairSeparation {
  /// body-body, body-filopodium, filopodium-filopodium (different cells), self (one cell)
  std::string pair_class;
  std::string a, b;  ///< as in contacts.csv: cell<k>, cell<k>.fil<label>
  /// Signed surface-to-surface distance [µm]; +infinity when farther apart than the reach.
  double distance_um = std::numeric_limits<double>::infinity();
};

struct AuditSettings {
  double reach_um = 0.5;             ///< gaps beyond this are reported as +infinity, > 0
  double depth_tolerance_um = 1e-3;  ///< accuracy of penetration depths, > 0
};

/// Every pair of components that are within the reach of each other.
std::vector<PairSeparation> audit_frame(const AuditFrame& frame,
                                        const AuditSettings& settings = {});

/// The boundary triangles of a tetrahedral mesh (faces of exactly one tetrahedron), oriented
/// outwards when the tetrahedra are positively oriented.
Mat3Xi boundary_triangles(const Mat4Xi& tets);

}  // namespace filosim::test
