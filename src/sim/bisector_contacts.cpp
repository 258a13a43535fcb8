#include "sim/bisector_contacts.h"

#include <array>

#include "collision/directional_depth.h"

namespace filosim {
namespace {

std::array<Vec3, 3> vertices(const MechanicalModel& model, const ContactSide& side) {
  const Mat3X& x = model.body(side.component).positions();
  return {x.col(side.nodes[0]), x.col(side.nodes[1]), x.col(side.nodes[2])};
}

Vec3 outward_normal(const std::array<Vec3, 3>& t) {
  const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]);
  return n.norm() > 0.0 ? Vec3(n.normalized()) : Vec3::Zero();
}

// False when the pair is no row (its triangles do not face each other along the bisector).
bool along_bisector(const MechanicalModel& model, Contact& c) {
  const std::array<Vec3, 3> a = vertices(model, c.a), b = vertices(model, c.b);
  const Vec3 m = outward_normal(a) - outward_normal(b);
  if (!(m.norm() > 1e-6)) return true;  // faces parallel and alike: keep the record
  const Vec3 n = m.normalized();
  const DirectionalDepth d = directional_depth(a, b, n);
  if (!d.found) return false;
  c.normal = n;
  c.gap_um = -d.depth;  // depth = max n·(x − y): how far b is behind a along n
  c.a.weights = d.weights_a;
  c.b.weights = d.weights_b;
  c.a.point_um = d.point_a;
  c.b.point_um = d.point_b;
  return true;
}

}  // namespace

void put_body_pairs_along_bisector(std::vector<Contact>& contacts, const MechanicalModel& model) {
  std::size_t out = 0;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    Contact& c = contacts[i];
    const bool body_pair =
        c.a.kind == PrimitiveKind::triangle && c.b.kind == PrimitiveKind::triangle;
    if (body_pair && !along_bisector(model, c)) continue;
    if (out != i) contacts[out] = std::move(c);
    ++out;
  }
  contacts.resize(out);
}

}  // namespace filosim
