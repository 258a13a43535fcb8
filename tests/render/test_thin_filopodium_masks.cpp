// Filopodium masks for radii from 0.05 to 0.5 um at the paper's voxel (0.126 x 0.126 x 1.0 um,
// scenes/paper/two_cells.toml) and on a cubic grid of its lateral size: every filopodium that
// leaves its body has voxels, its mask is one 6-connected piece from the body to the tip,
// attached to the body in the cell mask, and where the voxel spacing resolves the radius its
// volume is the capsule's (docs/outputs.md, ground truth). Prints the figures per radius.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "geometry/closest_points.h"
#include "geometry/surface_extraction.h"
#include "render/label_raster.h"
#include "render_fixtures.h"

namespace filosim {
namespace {

// The body, a box whose faces lie on voxel faces laterally and, on the paper's grid, in z.
const Vec3 kBodyLo(0.504, 0.504, 1.0), kBodyHi(4.536, 4.536, 5.0);
constexpr double kInside = 1.2;   // root depth along the axis, > any radius even obliquely
constexpr double kOutside = 2.5;  // axis length from the body's face to the tip
constexpr int kOffsets = 8;       // sub-voxel shifts of the filopodium per case

// A direction and the point where the axis leaves the body through face `face_axis` (+x or +z).
struct Orientation {
  const char* name;
  Vec3 direction;
  Vec3 exit;
  int face_axis;
};

// The worst cases for the centre rule are the axis on a voxel edge (0.504 um from the nearest
// centres on the paper's grid) and nearly along a voxel face.
const std::vector<Orientation>& orientations() {
  static const std::vector<Orientation> o = {
      {"along x on a voxel edge", Vec3(1, 0, 0), Vec3(4.536, 2.52, 3.0), 0},
      {"nearly along a voxel face", Vec3(1, 0.003, 0.02).normalized(), Vec3(4.536, 2.52, 3.0), 0},
      {"lateral diagonal", Vec3(1, 1, 0).normalized(), Vec3(4.536, 2.0, 3.0), 0},
      {"diagonal", Vec3(1, 1, 1).normalized(), Vec3(4.536, 2.0, 2.6), 0},
      {"along z on a voxel edge", Vec3(0, 0, 1), Vec3(2.52, 2.52, 5.0), 2},
  };
  return o;
}

VoxelGridGeometry grid_of(const Vec3& voxel) {
  VoxelGridGeometry g;
  g.voxel_size_um = voxel;
  g.size = Vec3(8.0, 6.0, 9.0).cwiseQuotient(voxel).array().ceil().cast<int>();
  return g;
}

// Components of the voxels where `in` holds, by face adjacency.
int components6(const VoxelGridGeometry& g, const std::vector<bool>& in) {
  std::vector<bool> seen(in.size(), false);
  int count = 0;
  std::vector<Vec3i> stack;
  for (int k = 0; k < g.size.z(); ++k)
    for (int j = 0; j < g.size.y(); ++j)
      for (int i = 0; i < g.size.x(); ++i) {
        const auto v0 = static_cast<std::size_t>(g.linear_index(i, j, k));
        if (!in[v0] || seen[v0]) continue;
        ++count;
        seen[v0] = true;
        stack.assign(1, Vec3i(i, j, k));
        while (!stack.empty()) {
          const Vec3i c = stack.back();
          stack.pop_back();
          for (int a = 0; a < 3; ++a)
            for (int s : {-1, 1}) {
              Vec3i n = c;
              n[a] += s;
              if (n[a] < 0 || n[a] >= g.size[a]) continue;
              const auto v = static_cast<std::size_t>(g.linear_index(n.x(), n.y(), n.z()));
              if (!in[v] || seen[v]) continue;
              seen[v] = true;
              stack.push_back(n);
            }
        }
      }
  return count;
}

struct CaseResult {
  long voxels = 0;          // in the filopodium mask
  long centre_voxels = 0;   // of those, the ones the centre rule alone gives
  bool connected = false;   // filopodium mask and cell mask each one 6-connected piece
  double volume_ratio = 0;  // mask volume / the capsule's volume outside the body
};

bool in_body(const Vec3& p) {
  return (p.array() > kBodyLo.array()).all() && (p.array() < kBodyHi.array()).all();
}

Vec3 voxel_centre(const VoxelGridGeometry& g, const Vec3i& v) {
  return g.origin_um + (v.cast<double>().array() + 0.5).matrix().cwiseProduct(g.voxel_size_um);
}

CaseResult rasterize_case(const VoxelGridGeometry& grid, const Orientation& o, double radius,
                          const Vec3& shift) {
  Geometry g;
  CellGeometry cell = test::make_cell(1, test::box_mesh(kBodyLo, kBodyHi, Vec3i(4, 4, 4)));
  cell.surface = extract_surface(cell.mesh);
  g.cells.push_back(std::move(cell));
  const Vec3 exit = o.exit + shift;
  const Vec3 root = exit - kInside * o.direction, tip = exit + kOutside * o.direction;
  g.filopodia.push_back(test::make_filopodium(1, 1, 0, test::straight_nodes(root, tip, 8), radius));
  const LabelMasks m = rasterize_labels(g, rest_frame(g), grid);

  CaseResult r;
  const double half_diagonal = 0.5 * grid.voxel_size_um.norm();
  std::vector<bool> fil(m.filopodia.size()), seg(m.cells.size());
  for (int k = 0; k < grid.size.z(); ++k)
    for (int j = 0; j < grid.size.y(); ++j)
      for (int i = 0; i < grid.size.x(); ++i) {
        const auto v = static_cast<std::size_t>(grid.linear_index(i, j, k));
        seg[v] = m.cells[v] == 1;
        fil[v] = m.filopodia[v] == 1;
        if (!fil[v]) continue;
        ++r.voxels;
        const Vec3 p = voxel_centre(grid, Vec3i(i, j, k));
        EXPECT_EQ(m.cells[v], 1);
        EXPECT_FALSE(in_body(p)) << "a filopodium voxel inside its body";
        // Beyond the capsule the rule adds only voxels the axis passes through, whose centres
        // are within half a voxel diagonal of it.
        const double axis = closest_segment_segment(p, p, root, tip).distance;
        EXPECT_LE(axis, std::max(radius, half_diagonal) + 1e-12);
        r.centre_voxels += axis <= radius;
      }
  // Every voxel the axis passes through is the filopodium's, unless the body holds its centre.
  for (int s = 0; s <= 4000; ++s) {
    const Vec3 p = root + (tip - root) * (s / 4000.0);
    const Vec3i v =
        (p - grid.origin_um).cwiseQuotient(grid.voxel_size_um).array().floor().cast<int>();
    if (in_body(voxel_centre(grid, v))) continue;
    EXPECT_TRUE(fil[static_cast<std::size_t>(grid.linear_index(v.x(), v.y(), v.z()))])
        << o.name << ", r " << radius << ": the axis at " << p.transpose();
  }
  r.connected = components6(grid, fil) == 1 && components6(grid, seg) == 1;
  // The capsule beyond the face: the cylinder from the face crossing to the tip (an oblique
  // cut takes as much as it adds), and the tip's half ball.
  const int a = o.face_axis;
  const double beyond = kOutside + shift[a] / o.direction[a];
  const double capsule = M_PI * radius * radius * beyond + 2.0 / 3.0 * M_PI * std::pow(radius, 3);
  r.volume_ratio = r.voxels * grid.voxel_size_um.prod() / capsule;
  return r;
}

// Per radius over every orientation and offset: the fewest voxels of a filopodium, the fewest the
// centre rule alone would give, whether all were connected, and per orientation the mean volume
// ratio over the offsets.
struct RadiusFigures {
  long min_voxels = -1, max_voxels = 0, min_centre_voxels = -1;
  bool all_connected = true;
  std::vector<double> mean_ratio;  // per orientation
};

RadiusFigures sweep(const VoxelGridGeometry& grid, double radius) {
  RadiusFigures f;
  for (const Orientation& o : orientations()) {
    double ratio = 0.0;
    for (int s = 0; s < kOffsets; ++s) {
      const CaseResult c = rasterize_case(grid, o, radius, grid.voxel_size_um * s / kOffsets);
      EXPECT_GT(c.voxels, 0) << o.name << ", r " << radius << ", offset " << s;
      EXPECT_TRUE(c.connected) << o.name << ", r " << radius << ", offset " << s;
      f.min_voxels = f.min_voxels < 0 ? c.voxels : std::min(f.min_voxels, c.voxels);
      f.max_voxels = std::max(f.max_voxels, c.voxels);
      f.min_centre_voxels = f.min_centre_voxels < 0
                                ? c.centre_voxels
                                : std::min(f.min_centre_voxels, c.centre_voxels);
      f.all_connected = f.all_connected && c.connected;
      ratio += c.volume_ratio / kOffsets;
    }
    f.mean_ratio.push_back(ratio);
  }
  return f;
}

// The mask's volume, averaged over sub-voxel offsets (a single axis-aligned filopodium on a
// 1 um grid is sampled by one or two voxel planes, wherever it lies), is within these fractions
// of the capsule's: sampling errors scale with voxel / radius.
constexpr double kVolumeTolerance = 0.20;          // radius >= half the largest voxel extent
constexpr double kResolvedVolumeTolerance = 0.05;  // radius >= twice the largest voxel extent

void run_sweep(const char* title, const Vec3& voxel) {
  const VoxelGridGeometry grid = grid_of(voxel);
  const double largest = voxel.maxCoeff();
  std::printf("%s, voxel %.3f x %.3f x %.3f um\n", title, voxel.x(), voxel.y(), voxel.z());
  std::printf(
      "  r [um]  voxels min..max  centre rule min  6-connected  volume ratio per "
      "orientation (mean over %d offsets)\n",
      kOffsets);
  std::printf("  orientations:");
  for (const Orientation& o : orientations()) std::printf(" %s;", o.name);
  std::printf("\n");
  for (double r : {0.05, 0.1, 0.12, 0.15, 0.2, 0.3, 0.4, 0.5}) {
    const RadiusFigures f = sweep(grid, r);
    std::string ratios;
    for (double q : f.mean_ratio) ratios += " " + std::to_string(q).substr(0, 5);
    std::printf("  %5.2f  %6ld..%-6ld  %15ld  %11s %s\n", r, f.min_voxels, f.max_voxels,
                f.min_centre_voxels, f.all_connected ? "yes" : "NO", ratios.c_str());
    if (r < 0.5 * largest) continue;
    const double tolerance = r >= 2.0 * largest ? kResolvedVolumeTolerance : kVolumeTolerance;
    for (std::size_t o = 0; o < f.mean_ratio.size(); ++o) {
      EXPECT_NEAR(f.mean_ratio[o], 1.0, tolerance)
          << title << ", r " << r << ", " << orientations()[o].name;
    }
  }
}

TEST(ThinFilopodiumMasks, PaperVoxel) { run_sweep("paper voxel", Vec3(0.126, 0.126, 1.0)); }

TEST(ThinFilopodiumMasks, CubicVoxelOfThePapersLateralSize) {
  run_sweep("cubic voxel", Vec3::Constant(0.126));
}

}  // namespace
}  // namespace filosim
