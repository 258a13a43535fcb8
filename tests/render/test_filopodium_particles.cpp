// Filopodium texture: density in the tube (straight, bent, rooted in its body), and the
// embedding under bending and twist against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "render/filopodium_particle_seeding.h"
#include "render/texture.h"
#include "render_fixtures.h"

namespace filosim {
namespace {

constexpr double kPi = std::numbers::pi;

// A cell whose small body sits away from its filopodium (so none of the tube is inside it),
// unless the test places the filopodium at the body.
Geometry cell_with_filopodium(const Mat3X& nodes, double radius,
                              const Vec3& body_lo = Vec3(-10, -10, -10),
                              const Vec3& body_hi = Vec3(-9, -9, -9)) {
  Geometry g;
  g.cells.push_back(test::make_cell(1, test::box_mesh(body_lo, body_hi, Vec3i::Constant(2))));
  g.filopodia.push_back(test::make_filopodium(1, 1, 0, nodes, radius));
  return g;
}

TextureSpec dense_flat_texture() {
  TextureSpec spec;
  spec.contrast = 0.0;
  spec.particles_per_um3 = 50000;  // ~10⁵ particles: Poisson's relative spread 0.3 %
  return spec;
}

double distance_to_polyline(const Vec3& p, const Mat3X& x) {
  double d = INFINITY;
  for (Eigen::Index e = 0; e + 1 < x.cols(); ++e) {
    d = std::min(d, distance_to_segment(p, x.col(e), x.col(e + 1)));
  }
  return d;
}

// A straight chain's tube is one capsule, π r² L + 4/3 π r³, however many elements share it:
// joints must not be seeded twice.
TEST(FilopodiumParticles, StraightTubeHasTheRequestedDensity) {
  const double r = 0.3, length = 4.0;
  const Geometry g =
      cell_with_filopodium(test::straight_nodes(Vec3(0, 0, 0), Vec3(0, length, 0), 8), r);
  const TextureSpec spec = dense_flat_texture();
  const Texture t(g, spec, 3);
  const double volume = kPi * r * r * length + 4.0 / 3.0 * kPi * r * r * r;
  const double expected = spec.particles_per_um3 * spec.filopodium_brightness * volume;
  std::printf("straight tube: %lld particles, %.0f expected\n",
              static_cast<long long>(t.counts()[0].filopodia), expected);
  EXPECT_NEAR(t.counts()[0].filopodia / expected, 1.0, 0.02);
}

// A bent rest chain: the union of its capsules, whose volume a Monte Carlo estimate gives.
TEST(FilopodiumParticles, BentTubeHasTheRequestedDensity) {
  const double r = 0.3, bend_radius = 2.0;
  const int elements = 12;
  Mat3X nodes(3, elements + 1);
  for (int i = 0; i <= elements; ++i) {
    const double a = 0.5 * kPi * i / elements;
    nodes.col(i) = Vec3(bend_radius * std::sin(a), bend_radius * (1 - std::cos(a)), 0.0);
  }
  const Geometry g = cell_with_filopodium(nodes, r);
  const TextureSpec spec = dense_flat_texture();
  const Texture t(g, spec, 4);

  const Vec3 lo = nodes.rowwise().minCoeff().array() - r,
             hi = nodes.rowwise().maxCoeff().array() + r;
  RandomStream mc = RandomStream(4).child("test").child("volume");
  const int samples = 1000000;
  int inside = 0;
  for (int i = 0; i < samples; ++i) {
    const Vec3 p(mc.uniform(lo.x(), hi.x()), mc.uniform(lo.y(), hi.y()),
                 mc.uniform(lo.z(), hi.z()));
    inside += distance_to_polyline(p, nodes) <= r;
  }
  const double volume = (hi - lo).prod() * inside / samples;
  const double expected = spec.particles_per_um3 * spec.filopodium_brightness * volume;
  std::printf("bent tube: %lld particles, %.0f expected (tube %.4f um3)\n",
              static_cast<long long>(t.counts()[0].filopodia), expected, volume);
  EXPECT_NEAR(t.counts()[0].filopodia / expected, 1.0, 0.02);
  ParticlePositions p;
  t.positions(rest_frame(g), p);
  for (std::size_t i = t.filopodium_offset(0); i < p.size(); ++i) {
    ASSERT_LE(distance_to_polyline(p[i], nodes), r + 1e-12);
  }
}

// The root's half of the tube lies in the body, which the body's particles already fill: the
// filopodium seeds only what sticks out, π r² L + 2/3 π r³ for a tube normal to a face.
TEST(FilopodiumParticles, TubeInsideItsBodyIsNotSeededTwice) {
  const double r = 0.3, length = 2.0;
  // The body is the unit cube [3, 4] × [1.5, 2.5]², the tube leaves its face x = 4.
  const Geometry g =
      cell_with_filopodium(test::straight_nodes(Vec3(4, 2, 2), Vec3(4 + length, 2, 2), 4), r,
                           Vec3(3, 1.5, 1.5), Vec3(4, 2.5, 2.5));
  const TextureSpec spec = dense_flat_texture();
  const Texture t(g, spec, 5);
  const double volume = kPi * r * r * length + 2.0 / 3.0 * kPi * r * r * r;
  const double expected = spec.particles_per_um3 * spec.filopodium_brightness * volume;
  std::printf("rooted tube: %lld particles, %.0f expected outside the body\n",
              static_cast<long long>(t.counts()[0].filopodia), expected);
  EXPECT_NEAR(t.counts()[0].filopodia / expected, 1.0, 0.02);
  EXPECT_NEAR(t.counts()[0].body / spec.particles_per_um3, 1.0, 0.02);  // 1 µm³
  ParticlePositions p;
  t.positions(rest_frame(g), p);
  for (std::size_t i = t.filopodium_offset(0); i < p.size(); ++i) ASSERT_GE(p.x[i], 4.0 - 1e-12);
}

// A straight chain along x bent into a circular arc of radius R in the xy plane (node frames
// turned with the tangent): a particle at arc parameter s of element e with rest offset o
// (a straight chain's rest frames are the identity) lands at the chord point plus o turned by
// the angle of the arc there, e+s elements along: the slerp of two rotations about z is the
// rotation by the interpolated angle.
TEST(FilopodiumParticles, BendingCarriesTheTextureAndKeepsItInTheTube) {
  const double r = 0.15, length = 2.0, bend_radius = 1.0;
  const int elements = 10;
  const Geometry g =
      cell_with_filopodium(test::straight_nodes(Vec3::Zero(), Vec3(length, 0, 0), elements), r);
  TextureSpec spec;
  spec.particles_per_um3 = 20000;
  const Texture t(g, spec, 6);
  Frame bent = rest_frame(g);
  const double step = length / elements / bend_radius;  // angle per element
  for (int i = 0; i <= elements; ++i) {
    bent.filopodium_positions[0].col(i) =
        Vec3(bend_radius * std::sin(i * step), bend_radius * (1 - std::cos(i * step)), 0);
    bent.filopodium_rotations[0][i] = Quat(Eigen::AngleAxisd(i * step, Vec3::UnitZ()));
  }
  ParticlePositions p;
  t.positions(bent, p);
  const BeamParticles& beam = t.filopodium_particles()[0];
  ASSERT_GT(beam.size(), 1000u);
  const Mat3X& x = bent.filopodium_positions[0];
  for (std::size_t i = 0; i < beam.size(); ++i) {
    const int e = beam.element[i];
    const double s = beam.s[i];
    const Vec3 offset(beam.offset_x_um[i], beam.offset_y_um[i], beam.offset_z_um[i]);
    const Vec3 expected = (1 - s) * x.col(e) + s * x.col(e + 1) +
                          Eigen::AngleAxisd((e + s) * step, Vec3::UnitZ()) * offset;
    const Vec3 actual = p[t.filopodium_offset(0) + i];
    ASSERT_LE((actual - expected).norm(), 1e-12) << "particle " << i;
    ASSERT_LE(distance_to_polyline(actual, x), r + 1e-12) << "particle " << i;
  }
}

// Twisting the node frames about a straight chain's axis (positions unchanged) turns each
// cross-section by the interpolated twist angle.
TEST(FilopodiumParticles, TwistCarriesTheTexture) {
  const double r = 0.15, length = 2.0, total_twist = 0.5 * kPi;
  const int elements = 8;
  const Geometry g =
      cell_with_filopodium(test::straight_nodes(Vec3::Zero(), Vec3(length, 0, 0), elements), r);
  const Texture t(g, TextureSpec{}, 7);
  Frame twisted = rest_frame(g);
  for (int i = 0; i <= elements; ++i) {
    twisted.filopodium_rotations[0][i] =
        Quat(Eigen::AngleAxisd(total_twist * i / elements, Vec3::UnitX()));
  }
  ParticlePositions rest, now;
  t.positions(rest_frame(g), rest);
  t.positions(twisted, now);
  const BeamParticles& beam = t.filopodium_particles()[0];
  ASSERT_GT(beam.size(), 50u);
  double largest_turn = 0;
  for (std::size_t i = 0; i < beam.size(); ++i) {
    const std::size_t k = t.filopodium_offset(0) + i;
    const double angle = total_twist * (beam.element[i] + beam.s[i]) / elements;
    const Vec3 axis_point(rest.x[k], 0, 0);
    const Vec3 expected =
        axis_point + Eigen::AngleAxisd(angle, Vec3::UnitX()) * (rest[k] - axis_point);
    ASSERT_LE((now[k] - expected).norm(), 1e-12) << "particle " << i;
    largest_turn = std::max(largest_turn, (now[k] - rest[k]).norm());
  }
  EXPECT_GT(largest_turn, 0.1);  // the twist moved the far particles
}

}  // namespace
}  // namespace filosim
