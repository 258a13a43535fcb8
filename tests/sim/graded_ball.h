#pragma once
// A ball's tetrahedral mesh regraded towards one point of its surface by a conformal map, for
// contact tests that need fine elements only where the contact is.
//
// The map is the Möbius automorphism of the unit ball (a hyperbolic translation)
//     φ(y) = ((1 − |a|²)(y − a) − |y − a|² a) / (1 − 2 a·y + |a|²|y|²),   a = −α p,
// applied in ball coordinates y = (x − c) / R. It maps the ball and its boundary sphere onto
// themselves and is conformal, so tetrahedra keep their shapes (angles) while their size scales
// by (1 − α²) / (1 − 2 a·y + α²|y|²): by (1 − α) / (1 + α) at the pole p, 1 / (1 − α²) at the
// centre and (1 + α) / (1 − α) at the opposite pole.
#include "common/types.h"
#include "geometry/cell_geometry.h"

namespace filosim::test {

/// Regrades `cell` (a ball of centre `centre_um` and radius `radius_um` meshed uniformly)
/// towards its surface point in the unit direction `pole`, with 0 <= alpha < 1, then shifts
/// it so that its rest centroid is `centre_um` again (the trajectory starts there). Surface
/// topology is unchanged. Throws NumericalError if a tetrahedron turns over.
void regrade_ball(CellGeometry& cell, const Vec3& centre_um, double radius_um, const Vec3& pole,
                  double alpha);

/// Mean edge length of the boundary triangles whose centroid lies within `distance_um` of the
/// point `p` [µm] (0 if none).
double surface_edge_length_near(const CellGeometry& cell, const Vec3& p, double distance_um);

}  // namespace filosim::test
