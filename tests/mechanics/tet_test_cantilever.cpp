#include "tet_test_cantilever.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <limits>

#include "mechanics/tet_body.h"
#include "tet_test_materials.h"
#include "tet_test_meshes.h"
#include "tet_test_static.h"

namespace filosim::test {

TetMesh cantilever_mesh(int n) {
  return box_mesh(10 * n, n, n, Vec3(kBarLength, kBarSide, kBarSide));
}

std::vector<Eigen::Index> clamped_nodes(const TetMesh& mesh) {
  std::vector<Eigen::Index> clamped;
  for (Eigen::Index i = 0; i < mesh.node_count(); ++i) {
    if (mesh.rest_positions(0, i) < 1e-9) clamped.push_back(i);
  }
  return clamped;
}

VecX tip_weights(const TetMesh& mesh) {
  VecX w = VecX::Zero(mesh.node_count());
  for (Eigen::Index e = 0; e < mesh.tet_count(); ++e) {
    for (int skip = 0; skip < 4; ++skip) {
      std::array<Eigen::Index, 3> face{};
      int f = 0;
      for (int a = 0; a < 4; ++a) {
        if (a != skip) face[static_cast<size_t>(f++)] = mesh.tets(a, e);
      }
      bool on_tip = true;
      for (const Eigen::Index i : face)
        on_tip = on_tip && mesh.rest_positions(0, i) > kBarLength - 1e-9;
      if (!on_tip) continue;
      const Vec3 p0 = mesh.rest_positions.col(face[0]);
      const double area = 0.5 * (mesh.rest_positions.col(face[1]) - p0)
                                    .cross(mesh.rest_positions.col(face[2]) - p0)
                                    .norm();
      for (const Eigen::Index i : face) w[i] += area / 3;
    }
  }
  return w;
}

double timoshenko_compliance(double young_pa, double poisson) {
  const double inertia = std::pow(kBarSide, 4) / 12, area = kBarSide * kBarSide;
  const double shear_modulus = young_pa / (2 * (1 + poisson));
  const double kappa = 10 * (1 + poisson) / (12 + 11 * poisson);
  return std::pow(kBarLength, 3) / (3 * young_pa * inertia) +
         kBarLength / (kappa * shear_modulus * area);
}

double tet_cantilever_compliance(int n, double young_pa, double poisson) {
  const TetMesh mesh = cantilever_mesh(n);
  Material material = paper_body_material();
  material.young_pa = young_pa;
  material.poisson = poisson;
  const TetBody body(mesh, material, {kPaperTimeStep, 0.0, clamped_nodes(mesh)});
  const VecX w = tip_weights(mesh);
  VecX load = VecX::Zero(3 * mesh.node_count());
  for (Eigen::Index i = 0; i < mesh.node_count(); ++i) load[3 * i + 2] = w[i] / w.sum();
  const VecX u = solve_linear_static(body, VecX::Zero(load.size()), load);
  double deflection = 0.0;
  for (Eigen::Index i = 0; i < mesh.node_count(); ++i) deflection += w[i] * u[3 * i + 2];
  return deflection / w.sum();
}

void expect_cantilever_convergence(const std::vector<int>& sizes, double poisson,
                                   double finest_tolerance) {
  const double young = 1e4, exact = timoshenko_compliance(young, poisson);
  double previous = std::numeric_limits<double>::infinity();
  for (const int n : sizes) {
    const double error = std::abs(tet_cantilever_compliance(n, young, poisson) - exact) / exact;
    std::cout << "nu = " << poisson << ", " << n << " x " << n << " x " << 10 * n
              << " cells: relative error " << error << "\n";
    EXPECT_LT(error, previous) << n;
    previous = error;
  }
  EXPECT_LT(previous, finest_tolerance);
}

}  // namespace filosim::test
