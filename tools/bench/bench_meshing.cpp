// Meshing time of the paper's cell bodies (ellipsoids 7×5.5×4 µm and 6.5×6×4 µm, roughness
// 0.6 µm at 3 µm feature size) at 1 µm and at a finer size (default 0.5 µm), with counts and
// quality figures, and the geometry of the paper's two-cell scene (12 filopodia per cell) over
// several seeds. Times are printed as ratios to meshing a smooth sphere of radius 5 µm at 1 µm
// in the same run (absolute wall and CPU seconds alongside, for the record: on a shared machine
// the CPU time of this sequential work is the steadier figure). Usage: bench_meshing [h] [seeds]
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "common/error.h"
#include "common/stopwatch.h"
#include "geometry/build_geometry.h"
#include "geometry/cell_body.h"
#include "geometry/mesh_quality.h"

using namespace filosim;

namespace {

CellSpec cell(int label, const Vec3& center, const Vec3& radii, double roughness, double h) {
  CellSpec c;
  c.label = label;
  c.name = "cell-" + std::to_string(label);
  c.body.center_um = center;
  c.body.radii_um = radii;
  c.body.roughness_amplitude_um = roughness;
  c.body.mesh_size_um = h;
  c.filopodia.count = 12;
  c.filopodia.material = "filopodium";
  c.filopodia.length_um = {1.0, 2.5};
  c.filopodia.radius_um = {0.15, 0.15};
  c.filopodia.bend_rad = {0.0, 40.0 * 3.14159265358979 / 180.0};
  return c;
}

Scene scene(std::vector<CellSpec> cells, std::uint64_t seed) {
  Scene s;
  s.info.seed = seed;
  s.cells = std::move(cells);
  return s;
}

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

Scene paper_scene(double h, std::uint64_t seed) {
  return scene({cell(1, Vec3(13, 17, 9), Vec3(7, 5.5, 4), 0.6, h),
                cell(2, Vec3(30, 18, 9), Vec3(6.5, 6, 4), 0.6, h)},
               seed);
}

}  // namespace

int main(int argc, char** argv) {
  const double fine = argc > 1 ? std::atof(argv[1]) : 0.5;
  const int seeds = argc > 2 ? std::atoi(argv[2]) : 10;
  const Scene base_scene = scene({cell(1, Vec3::Zero(), Vec3(5, 5, 5), 0.0, 1.0)}, 1);
  Stopwatch w;
  double cpu = cpu_seconds();
  const CellGeometry base = build_cell_body(base_scene, base_scene.cells[0]);
  const double base_s = w.seconds(), base_cpu = cpu_seconds() - cpu;
  std::printf("baseline: smooth sphere r = 5 um at 1 um: %.3f s wall, %.3f s CPU, %ld tets\n",
              base_s, base_cpu, static_cast<long>(base.mesh.tet_count()));
  std::printf("%-16s %5s %7s %7s %9s %7s %6s %6s %8s %8s %7s %9s\n", "cell", "h_um", "wall_s",
              "cpu_s", "cpu_ratio", "tets", "nodes", "tris", "min_dih", "max_dih", "max_re",
              "mean_edge");
  for (const double h : {1.0, fine}) {
    const Scene s = paper_scene(h, 1);
    for (const CellSpec& c : s.cells) {
      w.restart();
      cpu = cpu_seconds();
      const CellGeometry g = build_cell_body(s, c);
      const double t = w.seconds(), t_cpu = cpu_seconds() - cpu;
      const Vec3 r = c.body.radii_um;
      std::printf(
          "%4.1fx%4.1fx%4.1f   %5.2f %7.3f %7.3f %9.2f %7ld %6ld %6ld %8.2f %8.2f %7.3f %9.3f\n",
          r.x(), r.y(), r.z(), h, t, t_cpu, t_cpu / base_cpu, static_cast<long>(g.mesh.tet_count()),
          static_cast<long>(g.mesh.node_count()), static_cast<long>(g.surface.triangles.cols()),
          g.quality.min_dihedral_deg, g.quality.max_dihedral_deg, g.quality.max_radius_edge_ratio,
          mean_edge_length(g.mesh));
    }
  }
  // The whole scene (bodies at 1 µm and 24 filopodia): time, and which seeds are rejected.
  int rejected = 0;
  double total = 0.0;
  cpu = cpu_seconds();
  for (int seed = 1; seed <= seeds; ++seed) {
    w.restart();
    try {
      const Geometry g = build_geometry(paper_scene(1.0, static_cast<std::uint64_t>(seed)));
    } catch (const InputError& e) {
      ++rejected;
      std::printf("seed %d rejected: %s\n", seed, e.what());
    }
    total += w.seconds();
  }
  const double scene_cpu = (cpu_seconds() - cpu) / seeds;
  std::printf(
      "paper two-cell scene at 1 um, %d seeds: %.3f s wall, %.3f s CPU per scene (CPU ratio "
      "%.2f), %d rejected\n",
      seeds, total / seeds, scene_cpu, scene_cpu / base_cpu, rejected);
}
