// A capsule chain bends like the FEM beam: a clamped straight filopodium under a small lateral
// tip force settles, in Bullet's own dynamics, to the beam's small-deflection tip displacement
// F L³/(3EI) + F L/(κGA) within 10 %; its springs carry the beam's EI/L_j and GJ/L_j.
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include "rigid/capsule_chain.h"
#include "rigid/pair_filter.h"
#include "rigid/rigid_scaling.h"
#include "rigid/rigid_world.h"

namespace filosim::rigid {
namespace {

FilopodiumGeometry straight_filopodium(double length_um, double segment_um, double radius_um) {
  FilopodiumGeometry f;
  f.label = 1;
  f.cell = 1;
  f.radius_um = radius_um;
  f.root = RootKind::clamped;
  const int k = static_cast<int>(std::lround(length_um / segment_um));
  f.rest_positions.resize(3, k + 1);
  for (int j = 0; j <= k; ++j) {
    f.rest_positions.col(j) = Vec3(length_um * j / k, 0, 0);
    f.rest_rotations.push_back(Quat::Identity());
  }
  return f;
}

Material filopodium_material() {
  Material m;
  m.young_pa = 5e5;
  m.poisson = 0.4;
  m.density_mg_per_um3 = 1e-9;
  return m;
}

// A chain clamped to a static body at x = 0, pulled at its tip by `force` until it settles.
struct ClampedChain {
  PairFilter filter{CollisionClasses{}, {Kind::body, Kind::chain}, {1, 1}};
  RigidWorld world;
  btSphereShape anchor_shape{0.5};
  btRigidBody anchor;
  CapsuleChain chain;

  ClampedChain(const FilopodiumGeometry& f, const ChainLayout& layout, const RigidScaling& s)
      : world(s.solver_iterations, filter),
        anchor(btRigidBody::btRigidBodyConstructionInfo(0.0, nullptr, &anchor_shape)),
        chain(add_anchor(world, anchor), f, layout, {s.mass_scale, s.substep_s}, anchor, 1,
              btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter) {}
  ~ClampedChain() { world.world().removeRigidBody(&anchor); }

  static btDiscreteDynamicsWorld& add_anchor(RigidWorld& w, btRigidBody& a) {
    a.setUserIndex(0);
    w.world().addRigidBody(&a);
    return w.world();
  }

  // Substeps until the tip moves less than 1e-7 of the deflection per substep.
  Vec3 settle(const Vec3& force, double dt, const Vec3& rest_tip) {
    Vec3 last = rest_tip;
    for (int i = 0; i < 400000; ++i) {
      chain.damp_relative_motion();
      chain.apply_tip_force(force);
      world.step(dt);
      const Vec3 tip = chain.node_positions().rightCols<1>();
      if (i > 1000 && (tip - last).norm() < 1e-7 * (tip - rest_tip).norm()) return tip;
      last = tip;
    }
    ADD_FAILURE() << "the chain did not settle";
    return last;
  }
};

TEST(CapsuleChain, JointsCarryTheBeamsRigidities) {
  const FilopodiumGeometry f = straight_filopodium(2.0, 0.25, 0.15);
  const ChainLayout layout = chain_layout(f, filopodium_material());
  ASSERT_EQ(layout.joint_lengths_um.size(), 7u);
  // Torsion: the joints stand for the whole beam, their lengths sum to L; an interior joint
  // carries GJ/l.
  double sum = 0.0, end_load = 0.0;
  for (double l : layout.joint_lengths_um) sum += l;
  EXPECT_NEAR(sum, 2.0, 1e-12);
  EXPECT_NEAR(layout.torsion_stiffness(3), layout.section.torsional_rigidity_pn_um2() / 0.25, 1e-9);
  EXPECT_NEAR(layout.joint_lengths_um.front(), 0.375, 1e-12);
  // Bending: an interior joint carries EI/l up to the moment's variation over its piece, and
  // the joints' compliances weighted by the end-load moment make up ∫ (L − s)² ds = L³/3.
  const double ei = layout.section.bending_rigidity_pn_um2();
  EXPECT_NEAR(layout.bending_stiffness(3), ei / 0.25, 0.01 * ei / 0.25);
  for (int j = 0; j < 7; ++j) {
    const double arm = 2.0 - 0.25 * (j + 1);
    end_load += arm * arm * ei / layout.bending_stiffness(j);
  }
  EXPECT_NEAR(end_load, 8.0 / 3.0, 1e-12);
}

class TipLoad : public ::testing::TestWithParam<double> {};

TEST_P(TipLoad, BendsAsTheBeamWithinTenPercent) {
  const double length = GetParam();
  const FilopodiumGeometry f = straight_filopodium(length, 0.25, 0.15);
  const ChainLayout layout = chain_layout(f, filopodium_material());
  Scene scene;
  scene.info.time_step_s = 0.01;
  const RigidScaling s = rigid_scaling(scene, {layout});
  EXPECT_NEAR(s.joint_sampling, 0.2, 1e-9);
  ClampedChain c(f, layout, s);
  // Small: a deflection of about 1 % of L.
  const double ei = layout.section.bending_rigidity_pn_um2();
  const double force = 0.03 * ei / (length * length);
  const Vec3 rest_tip = f.rest_positions.rightCols<1>();
  const Vec3 tip = c.settle(Vec3(0, force, 0), s.substep_s, rest_tip);
  const double beam = force * length * length * length / (3.0 * ei) +
                      force * length / layout.section.shear_rigidity_pn();
  const double chain = tip.y() - rest_tip.y();
  std::cout << "L = " << length << " um: chain " << chain << " um, beam " << beam << " um, ratio "
            << chain / beam << '\n';
  EXPECT_NEAR(chain / beam, 1.0, 0.10);
  // It bends in the plane of the load and keeps its length.
  EXPECT_LT(std::abs(tip.z() - rest_tip.z()), 1e-3 * beam);
  EXPECT_NEAR(c.chain.spring_energy(), 0.5 * force * chain, 0.05 * 0.5 * force * chain);
}

// The paper's filopodia are 1 … 2.8 µm long (4 … 11 segments of 0.25 µm).
INSTANTIATE_TEST_SUITE_P(PaperLengths, TipLoad, ::testing::Values(1.0, 2.0, 2.75));

}  // namespace
}  // namespace filosim::rigid
