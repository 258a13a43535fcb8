#include "geometry/filopodium_builder.h"

#include <cmath>
#include <numbers>

#include "geometry/tet_locator.h"

namespace filosim {

FilopodiumAttributes draw_attributes(const Range& length_um, const Range& radius_um,
                                     const Range& bend_rad, double segment_length_um,
                                     const TipForceSpec& tip_force, RandomStream random) {
  FilopodiumAttributes a;
  a.shape.length_um = random.uniform(length_um.min, length_um.max);
  a.radius_um = random.uniform(radius_um.min, radius_um.max);
  a.shape.bend_rad = random.uniform(bend_rad.min, bend_rad.max);
  a.shape.torsion_per_um = a.shape.bend_rad / a.shape.length_um * random.uniform(-1.0, 1.0);
  a.shape.segment_length_um = segment_length_um;
  const double magnitude = random.uniform(tip_force.magnitude_pn.min, tip_force.magnitude_pn.max);
  a.tip_force_pn = tip_force.present ? magnitude : 0.0;
  return a;
}

Vec3 sample_cap(const Vec3& axis, double half_angle, RandomStream& random) {
  const double cos_theta = 1.0 - random.uniform() * (1.0 - std::cos(half_angle));
  const double sin_theta = std::sqrt(std::max(0.0, 1.0 - cos_theta * cos_theta));
  const double phi = 2.0 * std::numbers::pi * random.uniform();
  const Vec3 e1 = any_perpendicular(axis);
  const Vec3 e2 = axis.cross(e1);
  return (cos_theta * axis + sin_theta * (std::cos(phi) * e1 + std::sin(phi) * e2)).normalized();
}

Vec3 sample_perpendicular(const Vec3& t, RandomStream& random) {
  const double psi = 2.0 * std::numbers::pi * random.uniform();
  const Vec3 e1 = any_perpendicular(t);
  return std::cos(psi) * e1 + std::sin(psi) * t.cross(e1);
}

TetEmbedding surface_embedding(const CellGeometry& body, const SurfacePoint& p) {
  TetEmbedding e;
  e.tet = body.surface.triangle_tet[static_cast<std::size_t>(p.triangle)];
  for (int i = 0; i < 4; ++i) {
    const int node = body.mesh.tets(i, e.tet);
    for (int k = 0; k < 3; ++k) {
      if (body.surface.triangles(k, p.triangle) == node) e.barycentric[i] = p.barycentric[k];
    }
  }
  return e;
}

FilopodiumGeometry build_filopodium(const CellGeometry& body, const FilopodiumAttributes& a,
                                    const Placement& placement) {
  FilopodiumGeometry f;
  f.radius_um = a.radius_um;
  f.tip_force_pn = a.tip_force_pn;
  f.root_embedding = surface_embedding(body, placement.root);
  const Vec3 root = embedded_position(body.mesh.rest_positions, body.mesh.tets, f.root_embedding);
  const Centerline c =
      constant_curvature_centerline(root, placement.tangent, placement.bend_normal, a.shape);
  f.rest_positions = c.positions;
  f.rest_rotations = parallel_transport_frames(c.tangents, placement.bend_normal);
  return f;
}

}  // namespace filosim
