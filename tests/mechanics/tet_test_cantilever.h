#pragma once
// The cantilever of the mechanics tests: a 10 × 1 × 1 µm bar of Kuhn tetrahedra clamped at
// x = 0 (its core) under a tip shear load spread over the tip face by area, against
// Timoshenko's closed form δ = P L³ / (3 E I) + P L / (κ G A), κ = 10 (1 + ν) / (12 + 11 ν) for
// a rectangle (Cowper 1966).
#include <vector>

#include "geometry/tet_mesh.h"

namespace filosim::test {

inline constexpr double kBarLength = 10.0, kBarSide = 1.0;  // [µm]

/// The bar with n cells across and 10 n along, and its clamped (x = 0) nodes.
TetMesh cantilever_mesh(int n);
std::vector<Eigen::Index> clamped_nodes(const TetMesh& mesh);

/// Per node, its share of the tip face's area (a third of each boundary triangle on x = L).
VecX tip_weights(const TetMesh& mesh);

/// Timoshenko's tip deflection per unit load [µm/pN].
double timoshenko_compliance(double young_pa, double poisson);

/// The FE tip deflection per unit load (area-weighted mean over the tip face) [µm/pN].
double tet_cantilever_compliance(int n, double young_pa, double poisson);

/// Checks that the error against Timoshenko falls at each size and ends below the tolerance;
/// prints the errors.
void expect_cantilever_convergence(const std::vector<int>& sizes, double poisson,
                                   double finest_tolerance);

}  // namespace filosim::test
