// Body texture: the seeded density against the request, the noise modulation against an
// independent quadrature, containment at rest, and reproducibility.
#include <gtest/gtest.h>
#include <oneapi/tbb/global_control.h>

#include <cmath>
#include <cstdio>

#include "common/error.h"
#include "render/texture.h"
#include "render/texture_density.h"
#include "render_fixtures.h"

namespace filosim {
namespace {

Geometry box_cell(const Vec3& lo, const Vec3& hi, const Vec3i& cells) {
  Geometry g;
  g.cells.push_back(test::make_cell(1, test::box_mesh(lo, hi, cells)));
  return g;
}

ParticlePositions rest_positions(const Texture& t, const Geometry& g) {
  ParticlePositions p;
  t.positions(rest_frame(g), p);
  return p;
}

// particles_per_um3 is "the mean particle density inside cells" (docs/scene-format.md): at any
// contrast, whatever mean the noise happens to have over the cell.
TEST(BodyParticles, MeanDensityMatchesTheRequestWithin2Percent) {
  const Geometry g = box_cell(Vec3::Zero(), Vec3::Constant(5), Vec3i::Constant(10));
  const double volume = g.cells[0].rest_volume_um3;
  for (const double contrast : {0.0, 0.5, 0.9}) {
    for (const std::uint64_t seed : {1, 2, 3}) {
      TextureSpec spec;
      spec.contrast = contrast;
      const Texture t(g, spec, seed);
      const double density = static_cast<double>(t.counts()[0].body) / volume;
      const CellTextureDensity field(
          spec, g.cells[0].mesh,
          RandomStream(seed).child("texture").child("cell", 1).child("noise"));
      std::printf(
          "contrast %.1f seed %llu: %lld particles in %.1f um3, %.1f /um3 (requested %.0f;"
          " the noise's mean %.3f would give %.1f unnormalised)\n",
          contrast, static_cast<unsigned long long>(seed),
          static_cast<long long>(t.counts()[0].body), volume, density, spec.particles_per_um3,
          field.mean_noise(), spec.particles_per_um3 * (1 + contrast * field.mean_noise()));
      EXPECT_NEAR(density / spec.particles_per_um3, 1.0, 0.02);
      EXPECT_EQ(t.counts()[0].filopodia, 0);
    }
  }
}

// Thinning must give density ∝ 1 + contrast·n(x): counts where the noise is positive and where
// it is negative, against a midpoint quadrature of the requested density on a fine lattice.
TEST(BodyParticles, DensityFollowsTheNoise) {
  const double side = 4.0;
  const Geometry g = box_cell(Vec3::Zero(), Vec3::Constant(side), Vec3i::Constant(8));
  TextureSpec spec;
  spec.contrast = 0.9;
  spec.particles_per_um3 = 4000;
  const std::uint64_t seed = 7;
  const Texture t(g, spec, seed);
  const CellTextureDensity field(
      spec, g.cells[0].mesh, RandomStream(seed).child("texture").child("cell", 1).child("noise"));

  double expected[2] = {0, 0}, volume[2] = {0, 0};
  const int n = 100;
  const double h = side / n;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec3 p = (Vec3(i, j, k) + Vec3::Constant(0.5)) * h;
        const bool bright = field.noise(p) >= 0;
        expected[bright] += field.body_density(p) * h * h * h;
        volume[bright] += h * h * h;
      }
  double observed[2] = {0, 0};
  const ParticlePositions p = rest_positions(t, g);
  for (std::size_t i = 0; i < p.size(); ++i) observed[field.noise(p[i]) >= 0] += 1;
  for (int bin = 0; bin < 2; ++bin) {
    std::printf("noise %s 0: %.0f particles, %.0f expected\n", bin ? ">=" : "<", observed[bin],
                expected[bin]);
    EXPECT_NEAR(observed[bin] / expected[bin], 1.0, 0.02);
  }
  // Not a uniform density: the bright half is markedly denser than the dark half per volume.
  EXPECT_GT(observed[1] / volume[1], 1.2 * observed[0] / volume[0]);
}

TEST(BodyParticles, NoParticleOutsideItsCellAtRest) {
  // A box (exact inside test) and an ellipsoid mesh, whose polyhedron is inscribed in the
  // ellipsoid (boundary nodes on it, convex), so every particle satisfies the ellipsoid's
  // inequality.
  const Vec3 lo(1, 2, 3), hi(4, 4.5, 5);
  const Geometry box = box_cell(lo, hi, Vec3i(6, 5, 4));
  const ParticlePositions pb = rest_positions(Texture(box, TextureSpec{}, 11), box);
  ASSERT_GT(pb.size(), 10000u);
  for (std::size_t i = 0; i < pb.size(); ++i) {
    ASSERT_TRUE((pb[i].array() >= lo.array() - 1e-12).all() &&
                (pb[i].array() <= hi.array() + 1e-12).all())
        << "particle " << i << " at " << pb[i].transpose();
  }
  Geometry ell;
  const Vec3 centre(10, 10, 5), axes(3.5, 2.75, 2.0);
  ell.cells.push_back(test::make_cell(1, test::ellipsoid_mesh(centre, axes, 8)));
  const ParticlePositions pe = rest_positions(Texture(ell, TextureSpec{}, 11), ell);
  ASSERT_GT(pe.size(), 50000u);
  double worst = 0;
  for (std::size_t i = 0; i < pe.size(); ++i) {
    worst = std::max(worst, (pe[i] - centre).cwiseQuotient(axes).squaredNorm());
  }
  EXPECT_LE(worst, 1.0 + 1e-12);
}

TEST(BodyParticles, SameSeedSameParticlesOtherSeedOthers) {
  const Geometry g = box_cell(Vec3::Zero(), Vec3::Constant(3), Vec3i::Constant(6));
  const Texture a(g, TextureSpec{}, 5), b(g, TextureSpec{}, 5), c(g, TextureSpec{}, 6);
  const BodyParticles &pa = a.body_particles()[0], &pb = b.body_particles()[0],
                      &pc = c.body_particles()[0];
  EXPECT_EQ(pa.tet, pb.tet);
  EXPECT_EQ(pa.b1, pb.b1);
  EXPECT_EQ(pa.b2, pb.b2);
  EXPECT_EQ(pa.b3, pb.b3);
  EXPECT_NE(pa.b1, pc.b1);
}

TEST(BodyParticles, SeedingDoesNotDependOnTheThreadCount) {
  const Geometry g = box_cell(Vec3::Zero(), Vec3(6, 5, 4), Vec3i(12, 10, 8));
  const auto seeded = [&](int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    return Texture(g, TextureSpec{}, 9).body_particles()[0];
  };
  const BodyParticles one = seeded(1), two = seeded(2);
  EXPECT_EQ(one.tet, two.tet);
  EXPECT_EQ(one.b1, two.b1);
  EXPECT_EQ(one.b2, two.b2);
  EXPECT_EQ(one.b3, two.b3);
}

TEST(BodyParticles, InvalidSpecIsAnInputError) {
  const Geometry g = box_cell(Vec3::Zero(), Vec3::Ones(), Vec3i::Ones());
  TextureSpec spec;
  spec.contrast = 1.0;
  EXPECT_THROW(Texture(g, spec, 1), InputError);
  spec = TextureSpec{};
  spec.feature_size_um = std::nan("");
  EXPECT_THROW(Texture(g, spec, 1), InputError);
  spec = TextureSpec{};
  spec.noise = "worley";
  EXPECT_THROW(Texture(g, spec, 1), InputError);
}

}  // namespace
}  // namespace filosim
