// The phantom: counts per voxel, conserved, exactly moved by rigid motions, independent of the
// thread count; the grid's geometry.
#include <gtest/gtest.h>
#include <oneapi/tbb/global_control.h>

#include <cmath>
#include <stdexcept>

#include "common/error.h"
#include "render/phantom_renderer.h"
#include "render_fixtures.h"

namespace filosim {
namespace {

// A cell body with two filopodia, one straight and one curved, rooted at its faces.
Geometry test_cell(const Vec3& lo, int label = 1) {
  Geometry g;
  g.cells.push_back(
      test::make_cell(label, test::box_mesh(lo, lo + Vec3(3, 2.5, 2), Vec3i(6, 5, 4))));
  g.filopodia.push_back(test::make_filopodium(
      1, label, 0, test::straight_nodes(lo + Vec3(3, 1, 1), lo + Vec3(5, 1.5, 1.2), 6), 0.15));
  Mat3X curve(3, 7);
  for (int i = 0; i <= 6; ++i) {
    const double a = 0.15 * i;
    curve.col(i) = lo + Vec3(1.5, 2.5, 1) + 2.0 * Vec3(0.3 * (1 - std::cos(a)), std::sin(a), 0);
  }
  g.filopodia.push_back(test::make_filopodium(2, label, 1, curve, 0.15));
  return g;
}

// The paper's phantom voxel (0.126 × 0.126 × 1.0 µm output voxels, oversampling 2 × 2 × 8).
VoxelGridGeometry paper_grid(const Vec3i& size) {
  VoxelGridGeometry grid;
  grid.voxel_size_um = Vec3(0.063, 0.063, 0.125);
  grid.size = size;
  return grid;
}

double sum(const PhantomGrid& p) {
  double s = 0;
  for (const float v : p.values) s += v;
  return s;
}

// A smooth non-rigid deformation of every node, and bending of the filopodia.
Frame deformed_frame(const Geometry& g, double amount) {
  Frame f = rest_frame(g);
  const auto warp = [&](Mat3X& x) {
    for (Eigen::Index i = 0; i < x.cols(); ++i) {
      const Vec3 p = x.col(i);
      x.col(i) += amount * Vec3(std::sin(p.y()), 0.5 * std::cos(p.z() + p.x()), 0.3 * p.x());
    }
  };
  for (Mat3X& x : f.body_positions) warp(x);
  for (std::size_t k = 0; k < f.filopodium_positions.size(); ++k) {
    warp(f.filopodium_positions[k]);
    for (std::size_t i = 0; i < f.filopodium_rotations[k].size(); ++i) {
      f.filopodium_rotations[k][i] =
          Quat(Eigen::AngleAxisd(amount * i, Vec3::UnitZ())) * f.filopodium_rotations[k][i];
    }
  }
  return f;
}

TEST(Phantom, VoxelsCountParticlesAndTheCountNeverChanges) {
  const Geometry g = test_cell(Vec3(2, 2, 2));
  const Texture texture(g, TextureSpec{}, 1);
  PhantomRenderer renderer(texture, paper_grid(Vec3i(160, 130, 64)));
  const std::int64_t n = texture.particle_count();
  ASSERT_GT(n, 10000);
  for (const double amount : {0.0, 0.1, 0.3, 0.05}) {
    const PhantomGrid& phantom = renderer.render(deformed_frame(g, amount));
    EXPECT_EQ(texture.particle_count(), n);
    EXPECT_EQ(renderer.positions().size(), static_cast<std::size_t>(n));
    EXPECT_EQ(renderer.last_timing().particles_outside, 0);
    EXPECT_EQ(sum(phantom), static_cast<double>(n)) << "deformation " << amount;
    // Every voxel holds the number of particles in it: recount one particle's voxel.
    const ParticlePositions& p = renderer.positions();
    const std::int64_t v = phantom.grid.voxel_of(p.x[0], p.y[0], p.z[0]);
    ASSERT_GE(v, 0);
    int in_voxel = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      in_voxel += phantom.grid.voxel_of(p.x[i], p.y[i], p.z[i]) == v;
    EXPECT_EQ(phantom.values[v], static_cast<float>(in_voxel));
  }
}

TEST(Phantom, ParticlesOutsideTheGridAreCountedNotSplatted) {
  const Geometry g = test_cell(Vec3(2, 2, 2));
  const Texture texture(g, TextureSpec{}, 1);
  PhantomRenderer renderer(texture, paper_grid(Vec3i(160, 130, 64)));
  // Half the cell out through the grid's x = 0 face.
  const PhantomGrid& phantom =
      renderer.render(test::rigidly_moved_frame(g, Mat3::Identity(), Vec3(-3.5, 0, 0)));
  const std::int64_t outside = renderer.last_timing().particles_outside;
  EXPECT_GT(outside, 0);
  EXPECT_LT(outside, texture.particle_count());
  EXPECT_EQ(sum(phantom) + static_cast<double>(outside),
            static_cast<double>(texture.particle_count()));
}

// Translating a cell by whole voxels translates its phantom: the same counts, shifted. (Equal
// unless a particle lies within a rounding of a voxel face, which random positions never do.)
TEST(Phantom, RigidTranslationShiftsThePhantomExactly) {
  const Geometry g = test_cell(Vec3(2, 2, 2));
  const Texture texture(g, TextureSpec{}, 2);
  const VoxelGridGeometry grid = paper_grid(Vec3i(160, 130, 64));
  PhantomRenderer renderer(texture, grid);
  const std::vector<float> at_rest = renderer.render(rest_frame(g)).values;
  const Vec3i shift(13, -7, 5);
  const Vec3 translation = shift.cast<double>().cwiseProduct(grid.voxel_size_um);
  const PhantomGrid& moved =
      renderer.render(test::rigidly_moved_frame(g, Mat3::Identity(), translation));
  ASSERT_EQ(renderer.last_timing().particles_outside, 0);
  std::int64_t mismatches = 0;
  for (int k = 0; k < grid.size.z(); ++k)
    for (int j = 0; j < grid.size.y(); ++j)
      for (int i = 0; i < grid.size.x(); ++i) {
        const Vec3i from = Vec3i(i, j, k) - shift;
        const bool inside = (from.array() >= 0).all() && (from.array() < grid.size.array()).all();
        const float expected =
            inside ? at_rest[grid.linear_index(from.x(), from.y(), from.z())] : 0.0f;
        mismatches += moved.at(i, j, k) != expected;
      }
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(sum(moved), static_cast<double>(texture.particle_count()));
  // Rendering the rest frame again clears exactly what the moved frame filled.
  EXPECT_EQ(renderer.render(rest_frame(g)).values, at_rest);
}

// A quarter turn about the z axis through the grid's centre maps voxel (i, j, k) to
// (n − 1 − j, i, k) on a grid with square xy voxels.
TEST(Phantom, QuarterTurnRotatesThePhantom) {
  const Geometry g = test_cell(Vec3(0.5, 0.3, 1));
  const Texture texture(g, TextureSpec{}, 3);
  VoxelGridGeometry grid = paper_grid(Vec3i(200, 200, 48));
  grid.origin_um = Vec3(-6.3, -6.3, 0);  // centred on the z axis
  PhantomRenderer renderer(texture, grid);
  const std::vector<float> at_rest = renderer.render(rest_frame(g)).values;
  ASSERT_EQ(renderer.last_timing().particles_outside, 0);
  Mat3 quarter;
  quarter << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  const PhantomGrid& turned = renderer.render(test::rigidly_moved_frame(g, quarter, Vec3::Zero()));
  ASSERT_EQ(renderer.last_timing().particles_outside, 0);
  std::int64_t mismatches = 0;
  const int n = grid.size.x();
  for (int k = 0; k < grid.size.z(); ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        mismatches += turned.at(n - 1 - j, i, k) != at_rest[grid.linear_index(i, j, k)];
      }
  EXPECT_EQ(mismatches, 0);
}

TEST(Phantom, IdenticalForOneAndTwoThreads) {
  Geometry g = test_cell(Vec3(1, 1, 1), 1);
  Geometry other = test_cell(Vec3(5, 4, 1), 2);
  g.cells.push_back(other.cells[0]);
  for (FilopodiumGeometry f : other.filopodia) {
    f.label += 2;
    g.filopodia.push_back(f);
  }
  const auto render = [&](int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    const Texture texture(g, TextureSpec{}, 4);
    PhantomRenderer renderer(texture, paper_grid(Vec3i(160, 130, 64)));
    renderer.render(rest_frame(g));
    const std::vector<float> phantom = renderer.render(deformed_frame(g, 0.2)).values;
    EXPECT_GT(texture.particle_count(), 25000);
    EXPECT_EQ(renderer.last_timing().particles_outside, 0);
    return std::make_pair(phantom, renderer.positions());
  };
  const auto [phantom1, positions1] = render(1);
  const auto [phantom2, positions2] = render(2);
  EXPECT_EQ(positions1.x, positions2.x);
  EXPECT_EQ(positions1.y, positions2.y);
  EXPECT_EQ(positions1.z, positions2.z);
  EXPECT_EQ(phantom1, phantom2);
}

TEST(Phantom, SameSeedSameParticles) {
  const Geometry g = test_cell(Vec3(1, 1, 1));
  const Texture a(g, TextureSpec{}, 8), b(g, TextureSpec{}, 8), c(g, TextureSpec{}, 9);
  ParticlePositions pa, pb, pc;
  a.positions(rest_frame(g), pa);
  b.positions(rest_frame(g), pb);
  c.positions(rest_frame(g), pc);
  EXPECT_EQ(pa.x, pb.x);
  EXPECT_EQ(pa.y, pb.y);
  EXPECT_EQ(pa.z, pb.z);
  EXPECT_NE(pa.x, pc.x);
  for (std::size_t f = 0; f < g.filopodia.size(); ++f) {
    EXPECT_EQ(a.filopodium_particles()[f].offset_y_um, b.filopodium_particles()[f].offset_y_um);
  }
}

TEST(Phantom, FrameNotMatchingTheGeometryIsRejected) {
  const Geometry g = test_cell(Vec3(1, 1, 1));
  const Texture texture(g, TextureSpec{}, 1);
  Frame f = rest_frame(g);
  f.filopodium_rotations[1].pop_back();
  ParticlePositions p;
  EXPECT_THROW(texture.positions(f, p), std::invalid_argument);
}

TEST(PhantomGrid, IsTheOutputGridRefinedByTheOversampling) {
  SceneInfo info;
  info.domain_min_um = Vec3(1, 2, 3);
  info.domain_max_um = Vec3(1 + 42.336, 2 + 34.65, 3 + 18);
  MicroscopeSpec m;
  m.has_voxel_size = true;
  m.voxel_size_um = Vec3(0.126, 0.126, 1.0);
  const VoxelGridGeometry g = phantom_grid_geometry(info, m);  // size from the domain
  EXPECT_EQ(g.size, Vec3i(672, 550, 144));
  EXPECT_EQ(g.origin_um, info.domain_min_um);
  EXPECT_DOUBLE_EQ(g.voxel_size_um.x(), 0.063);
  EXPECT_DOUBLE_EQ(g.voxel_size_um.z(), 0.125);
  m.size = Vec3i(10, 20, 30);
  m.oversampling = Vec3i(1, 2, 3);
  EXPECT_EQ(phantom_grid_geometry(info, m).size, Vec3i(10, 40, 90));
  m.has_voxel_size = false;
  EXPECT_THROW(phantom_grid_geometry(info, m), InputError);
}

TEST(PhantomGrid, VoxelOfFollowsTheOutputConvention) {
  VoxelGridGeometry g;
  g.origin_um = Vec3(1, 2, 3);
  g.voxel_size_um = Vec3(0.5, 0.25, 1);
  g.size = Vec3i(4, 8, 2);
  EXPECT_EQ(g.voxel_of(1, 2, 3), 0);  // a voxel holds its lower faces
  EXPECT_EQ(g.voxel_of(1.49, 2.26, 4.5), g.linear_index(0, 1, 1));
  EXPECT_EQ(g.voxel_of(3, 2, 3), -1);  // and not its upper ones
  EXPECT_EQ(g.voxel_of(0.99, 2, 3), -1);
  EXPECT_EQ(g.voxel_of(std::nan(""), 2, 3), -1);
  EXPECT_EQ(g.voxel_of(1e300, 2, 3), -1);
}

}  // namespace
}  // namespace filosim
