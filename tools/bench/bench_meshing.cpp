// Meshing time of the paper's cell bodies (ellipsoids 7×5.5×4 µm and 6.5×6×4 µm, roughness
// 0.6 µm at 3 µm feature size) at 1 µm and 0.5 µm, as ratios to meshing a smooth sphere of
// radius 5 µm at 1 µm in the same run, with counts and quality figures.
#include <cstdio>
#include <cstdlib>

#include "common/random.h"
#include "common/stopwatch.h"
#include "geometry/body_shape.h"
#include "geometry/mesh_implicit.h"
#include "geometry/mesh_quality.h"
#include "geometry/tet_mesh_measures.h"

using namespace filosim;

namespace {

struct Result {
  double seconds;
  TetMesh mesh;
};

Result mesh_body(const BodySpec& spec, std::uint64_t seed) {
  const RandomStream cell = RandomStream(seed).child("cell", 1);
  const RadialBody body(spec, cell.child("roughness"));
  ImplicitMeshSettings s;
  s.mesh_size_um = spec.mesh_size_um;
  s.facet_distance_um = 0.05 * spec.mesh_size_um;
  s.center_um = body.center();
  s.bounding_radius_um = 1.1 * body.bounding_radius();
  s.seed = static_cast<std::uint32_t>(cell.child("mesher").next_u64());
  Stopwatch w;
  TetMesh mesh = mesh_implicit([&](const Vec3& p) { return body.level(p); }, s);
  return {w.seconds(), std::move(mesh)};
}

BodySpec ellipsoid(Vec3 radii, double roughness, double mesh_size) {
  BodySpec b;
  b.radii_um = radii;
  b.roughness_amplitude_um = roughness;
  b.roughness_scale_um = 3.0;
  b.mesh_size_um = mesh_size;
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  const double finest = argc > 1 ? std::atof(argv[1]) : 0.5;
  const Result base = mesh_body(ellipsoid(Vec3(5, 5, 5), 0.0, 1.0), 1);
  std::printf("baseline: smooth sphere r = 5 um at 1 um: %.3f s, %ld tets\n", base.seconds,
              static_cast<long>(base.mesh.tet_count()));
  std::printf("%-22s %6s %8s %8s %9s %8s %8s %8s %10s %8s\n", "cell", "h_um", "seconds", "ratio",
              "tets", "nodes", "min_dih", "max_dih", "max_re", "mean_edge");
  const Vec3 cells[2] = {Vec3(7, 5.5, 4), Vec3(6.5, 6, 4)};
  for (const double h : {1.0, finest}) {
    for (const Vec3& r : cells) {
      const Result res = mesh_body(ellipsoid(r, 0.6, h), 1);
      const MeshQuality q = mesh_quality(res.mesh);
      std::printf(
          "%4.1fx%4.1fx%4.1f rough 0.6 %6.2f %8.3f %8.2f %9ld %8ld %8.2f %8.2f %10.3f %8.3f\n",
          r.x(), r.y(), r.z(), h, res.seconds, res.seconds / base.seconds,
          static_cast<long>(res.mesh.tet_count()), static_cast<long>(res.mesh.node_count()),
          q.min_dihedral_deg, q.max_dihedral_deg, q.max_radius_edge_ratio,
          mean_edge_length(res.mesh));
    }
  }
  // Volume error of the smooth paper ellipsoid at 1 µm.
  const Result smooth = mesh_body(ellipsoid(Vec3(7, 5.5, 4), 0.0, 1.0), 1);
  const double exact = 4.0 / 3.0 * 3.14159265358979 * 7 * 5.5 * 4;
  std::printf("smooth 7x5.5x4 at 1 um: volume error %.3f %%, %.3f s\n",
              100 * (mesh_volume(smooth.mesh) / exact - 1), smooth.seconds);
}
