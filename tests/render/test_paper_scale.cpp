// The two-cell scene at the paper's size (Sect. 3): particles per cell and time per frame for
// positions and splatting, printed for the report. Asserts only what must hold: the counts
// match the density, and the phantom holds every particle that is inside the grid.
#include <gtest/gtest.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/info.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <tuple>
#include <utility>
#include <vector>

#include "common/random.h"
#include "common/stopwatch.h"
#include "render/phantom_renderer.h"
#include "render_fixtures.h"

namespace filosim {
namespace {

// Twelve filopodia of radius 0.15 µm and length 1–2.5 µm rooted on the ellipsoid (centre c,
// semi-axes a), leaving it near the normal and curving gently, one node per ~0.25 µm.
void add_filopodia(Geometry& g, int cell, const Vec3& c, const Vec3& a, RandomStream r) {
  for (int k = 0; k < 12; ++k) {
    const Vec3 u = r.unit_vector();
    const Vec3 root = c + u.cwiseProduct(a);
    const Vec3 normal = u.cwiseQuotient(a).normalized();
    const Vec3 d = (normal + 0.4 * r.unit_vector().cross(normal)).normalized();
    const Vec3 bend = d.cross(r.unit_vector()).normalized();
    const double length = r.uniform(1.0, 2.5), curvature = r.uniform(0.0, 0.3);
    const int elements = static_cast<int>(std::ceil(length / 0.25));
    Mat3X nodes(3, elements + 1);
    for (int i = 0; i <= elements; ++i) {
      const double l = length * i / elements;
      nodes.col(i) = root + l * d + 0.5 * curvature * l * l * bend;
    }
    g.filopodia.push_back(
        test::make_filopodium(static_cast<int>(g.filopodia.size()) + 1, cell, k, nodes, 0.15));
  }
}

// Each cell translated by 0.6 µm per frame (0.03 µm per step, 20 steps) and gently deformed.
Frame moving_frame(const Geometry& g, int index) {
  Frame f = rest_frame(g);
  f.index = index;
  const auto move = [&](Mat3X& x, int cell) {
    const Vec3 step = (cell == 1 ? Vec3(0.6, 0.1, 0) : Vec3(-0.5, 0.2, 0)) * index;
    for (Eigen::Index i = 0; i < x.cols(); ++i) {
      const Vec3 p = x.col(i);
      x.col(i) = p + step + 0.05 * index * Vec3(std::sin(p.y()), std::cos(p.x()), 0.0);
    }
  };
  for (std::size_t c = 0; c < g.cells.size(); ++c) move(f.body_positions[c], g.cells[c].label);
  for (std::size_t k = 0; k < g.filopodia.size(); ++k)
    move(f.filopodium_positions[k], g.filopodia[k].cell);
  return f;
}

// Per-frame times: the median and the minimum over the frames, since this machine is shared and
// a descheduled frame says nothing about the code.
struct Timing {
  double positions_ms = 0, positions_min_ms = 0, splatting_ms = 0, splatting_min_ms = 0;
  double clear_ms = 0;
};

std::pair<double, double> median_and_min(std::vector<double> t) {
  std::sort(t.begin(), t.end());
  return {1e3 * t[t.size() / 2], 1e3 * t.front()};
}

Timing time_frames(const Texture& texture, const Geometry& g, const VoxelGridGeometry& grid,
                   int frames) {
  PhantomRenderer renderer(texture, grid);
  renderer.render(rest_frame(g));  // first touch of the grid's pages
  std::vector<double> positions, splatting;
  for (int i = 1; i <= frames; ++i) {
    const PhantomGrid& phantom = renderer.render(moving_frame(g, i));
    positions.push_back(renderer.last_timing().positions_s);
    splatting.push_back(renderer.last_timing().splatting_s);
    double total = 0;
    for (const float v : phantom.values) total += v;
    EXPECT_EQ(total + static_cast<double>(renderer.last_timing().particles_outside),
              static_cast<double>(texture.particle_count()));
  }
  Timing t;
  std::tie(t.positions_ms, t.positions_min_ms) = median_and_min(positions);
  std::tie(t.splatting_ms, t.splatting_min_ms) = median_and_min(splatting);
  // The baseline: clearing the whole phantom each frame instead of the voxels last filled.
  PhantomGrid scratch(grid);
  std::vector<double> clear;
  for (int i = 0; i < frames; ++i) {
    const Stopwatch clock;
    std::fill(scratch.values.begin(), scratch.values.end(), float(i));
    clear.push_back(clock.seconds());
  }
  t.clear_ms = median_and_min(clear).first;
  return t;
}

TEST(PaperScale, TwoCellsParticlesAndTimePerFrame) {
  const Vec3 centre1(17, 17, 9), axes1(3.5, 2.75, 2.0);      // 7 × 5.5 × 4 µm
  const Vec3 centre2(25.5, 17.5, 9), axes2(3.25, 3.0, 2.0);  // 6.5 × 6 × 4 µm
  Geometry g;
  g.cells.push_back(test::make_cell(1, test::ellipsoid_mesh(centre1, axes1, 16)));
  g.cells.push_back(test::make_cell(2, test::ellipsoid_mesh(centre2, axes2, 16)));
  const RandomStream shapes = RandomStream(1).child("test").child("filopodia");
  add_filopodia(g, 1, centre1, axes1, shapes.child("cell", 1));
  add_filopodia(g, 2, centre2, axes2, shapes.child("cell", 2));

  SceneInfo info;
  info.domain_max_um = Vec3(42.336, 34.65, 18);
  MicroscopeSpec microscope;
  microscope.has_voxel_size = true;
  microscope.voxel_size_um = Vec3(0.126, 0.126, 1.0);
  const VoxelGridGeometry grid = phantom_grid_geometry(info, microscope);

  const TextureSpec spec;  // defaults: 1000 /µm³, brightness 1.5
  const Texture texture(g, spec, 1);
  std::printf("phantom grid %d x %d x %d voxels of %.3f x %.3f x %.3f um (%.0f MB float32)\n",
              grid.size.x(), grid.size.y(), grid.size.z(), grid.voxel_size_um.x(),
              grid.voxel_size_um.y(), grid.voxel_size_um.z(), 4e-6 * grid.voxel_count());
  for (std::size_t c = 0; c < g.cells.size(); ++c) {
    const CellParticleCount& n = texture.counts()[c];
    std::printf("cell %d: %lld particles (body %lld in %.1f um3, 12 filopodia %lld)\n", n.label,
                static_cast<long long>(n.total()), static_cast<long long>(n.body),
                g.cells[c].rest_volume_um3, static_cast<long long>(n.filopodia));
    EXPECT_NEAR(n.body / (spec.particles_per_um3 * g.cells[c].rest_volume_um3), 1.0, 0.02);
    EXPECT_GT(n.filopodia, 0);
  }
  std::printf("seeding: %.0f ms\n", 1e3 * texture.seeding_seconds());

  const int frames = 20;
  const int threads = static_cast<int>(tbb::info::default_concurrency());
  const Timing all = time_frames(texture, g, grid, frames);
  Timing one;
  {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = time_frames(texture, g, grid, frames);
  }
  std::printf(
      "per frame (median, min over %d frames), %d threads: positions %.2f, %.2f ms;"
      " splatting %.2f, %.2f ms\n",
      frames, threads, all.positions_ms, all.positions_min_ms, all.splatting_ms,
      all.splatting_min_ms);
  std::printf(
      "per frame (median, min), 1 thread: positions %.2f, %.2f ms; splatting %.2f, %.2f ms"
      " (speed-up of the minima: %.2f, %.2f)\n",
      one.positions_ms, one.positions_min_ms, one.splatting_ms, one.splatting_min_ms,
      one.positions_min_ms / all.positions_min_ms, one.splatting_min_ms / all.splatting_min_ms);
  std::printf("splatting (median) / clearing the whole phantom (median %.1f ms): %.3f\n",
              all.clear_ms, all.splatting_ms / all.clear_ms);
}

}  // namespace
}  // namespace filosim
