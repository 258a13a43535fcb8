#pragma once
// A cheap test that two primitives are too far apart to be a contact, run before their exact
// closest points or GJK: of the candidates whose grown boxes overlap, about half are farther
// apart than the alarm distance (the two-cell paper scene: 330k of 640k triangle pairs, 410k
// of 590k capsule–triangle pairs), and the narrowphase is most of detection's time.
#include <span>

#include "collision/internal/pair_geometry.h"

namespace filosim {

/// True only when the convex hull of `points` (a capsule's axis: 2, a triangle: 3) and
/// `triangle` are certainly more than `reach_um` apart: their tight boxes, their projections on
/// the line between their centroids, or one side's points and the other triangle's plane are
/// farther apart than that. The margin (1e-6 of the reach) is far beyond the rounding of these
/// bounds and of the narrowphase's distances, which are between points of the primitives (the
/// exact closed forms' and GJK's alike) and so never below the true distance by more than
/// rounding: a pair this rejects is one the narrowphase finds at least `reach_um` apart.
bool certainly_apart(std::span<const Vec3> points, const TriangleVertices& triangle,
                     double reach_um);

}  // namespace filosim
