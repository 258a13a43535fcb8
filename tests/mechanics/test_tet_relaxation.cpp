// Implicit Euler is dissipative: a body released from a deformation with no load loses energy
// (kinetic + elastic) at every step and never gains any, over 10,000 steps, both overdamped
// (the paper's material, core held, mass floor) and undamped (Rayleigh 0, heavy enough that
// inertia matters), where only the scheme's numerical dissipation acts. The core is held in
// both: released free, a twisted undamped body ends spinning rigidly with ~1e-6 of its energy,
// because the assembled tangent R K_e Rᵀ is not rotation-consistent away from rest, so the
// linearised step does not conserve angular momentum exactly.
#include <gtest/gtest.h>

#include <iostream>

#include "mechanics/tet_body.h"
#include "mechanics/tet_core.h"
#include "tet_test_materials.h"
#include "tet_test_meshes.h"

namespace filosim {
namespace {

// A twist of `angle` rad per µm about z through the centroid, and a stretch along z.
Mat3X twisted(const Mat3X& rest, const Vec3& centroid, double angle, double stretch) {
  Mat3X x = rest;
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    const Vec3 p = rest.col(i) - centroid;
    const Mat3 r = Eigen::AngleAxisd(angle * p.z(), Vec3::UnitZ()).toRotationMatrix();
    x.col(i) = centroid + r * Vec3(p.x(), p.y(), stretch * p.z());
  }
  return x;
}

struct Relaxation {
  double initial = 0.0, final = 0.0;
  int gaining_steps = 0;        // steps whose energy rose by more than roundoff
  double worst_relative = 0.0;  // the largest relative rise above the roundoff floor
};

// Steps the body, comparing E = kinetic + elastic before and after each step. Roundoff: the
// energy is evaluated to ~1e-15 relative (allowed: 1e-12), and once the body is at rest to the
// last bit of its positions the energy is noise of order E_young V ε_machine², about
// (1e-15 / initial strain)² E₀ (allowed: 1e-26 E₀).
Relaxation relax(TetBody& body, int steps) {
  Relaxation r;
  double previous = body.kinetic_energy() + body.elastic_energy();
  r.initial = previous;
  const double floor = 1e-26 * r.initial;
  for (int s = 0; s < steps; ++s) {
    EXPECT_EQ(body.free_motion(), StepStatus::ok);
    const double energy = body.kinetic_energy() + body.elastic_energy();
    if (energy - previous > 1e-12 * previous + floor) ++r.gaining_steps;
    if (previous > 1e6 * floor)
      r.worst_relative = std::max(r.worst_relative, (energy - previous) / previous);
    previous = energy;
  }
  r.final = previous;
  return r;
}

TEST(TetRelaxation, OverdampedBodyWithCoreLosesEnergyMonotonically) {
  const TetMesh mesh = test::ball_mesh(1, 3.0);
  const std::vector<Eigen::Index> core = select_core_nodes(mesh, 0.5);
  TetBody body(mesh, test::paper_body_material(),
               {test::kPaperTimeStep, test::kPaperMassRatio, core});
  Mat3X start = twisted(mesh.rest_positions, body.rest_centroid(), 0.2, 1.3);
  for (const Eigen::Index i : core) start.col(i) = mesh.rest_positions.col(i);
  body.set_positions(start);
  const Relaxation r = relax(body, 10000);
  EXPECT_EQ(r.gaining_steps, 0);
  EXPECT_LT(r.final, 1e-20 * r.initial);
  std::cout << "overdamped: energy " << r.initial << " -> " << r.final
            << " pN um, largest relative change per step above the floor " << r.worst_relative
            << "\n";
}

TEST(TetRelaxation, UndampedBodyWithCoreLosesEnergyMonotonically) {
  const TetMesh mesh = test::ball_mesh(1, 3.0);
  Material material = test::paper_body_material();
  material.rayleigh_mass_per_s = 0.0;
  material.rayleigh_stiffness_s = 0.0;
  material.density_mg_per_um3 = 1.0;  // node mass ~ h² K: a few steps per oscillation
  const std::vector<Eigen::Index> core = select_core_nodes(mesh, 0.5);
  TetBody body(mesh, material, {test::kPaperTimeStep, test::kPaperMassRatio, core});
  Mat3X start = twisted(mesh.rest_positions, body.rest_centroid(), 0.3, 1.2);
  for (const Eigen::Index i : core) start.col(i) = mesh.rest_positions.col(i);
  body.set_positions(start);
  const Relaxation r = relax(body, 10000);
  EXPECT_EQ(r.gaining_steps, 0);
  EXPECT_LT(r.final, 1e-3 * r.initial);
  std::cout << "undamped: energy " << r.initial << " -> " << r.final
            << " pN um, largest relative change per step above the floor " << r.worst_relative
            << "\n";
}

}  // namespace
}  // namespace filosim
