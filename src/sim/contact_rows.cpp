#include "sim/contact_rows.h"

namespace filosim {
namespace {

void add_side(const ContactSide& side, double sign, const Vec3& normal,
              const MechanicalModel& model, ConstraintRow& row) {
  for (int i = 0; i < side.node_count; ++i) {
    const Eigen::Index dof = model.dof_of(side.component, side.nodes[static_cast<std::size_t>(i)]);
    if (dof < 0 || side.weights[i] == 0.0) continue;
    for (int k = 0; k < 3; ++k) {
      if (normal[k] != 0.0) {
        row.entries.push_back({side.component, dof + k, sign * side.weights[i] * normal[k]});
      }
    }
  }
}

Vec3 outward_normal(const MechanicalModel& model, const ContactSide& side) {
  const Mat3X& x = model.body(side.component).positions();
  const Vec3 n = (x.col(side.nodes[1]) - x.col(side.nodes[0]))
                     .cross(x.col(side.nodes[2]) - x.col(side.nodes[0]));
  return n.norm() > 0.0 ? Vec3(n.normalized()) : Vec3::Zero();
}

// Two body surfaces, triangle against triangle: the row pushes along the bisector of the two
// outward normals, m = n_a − n_b, and measures the gap along it. The closest-point direction of
// the contact record is unreliable there: when a vertex slides past an edge of the other surface
// the two triangles cross without either closest point lying directly behind the other face, so
// the direction flips while the gap stays positive (contact.h keeps the unsigned distance
// there). Such a row contradicts its neighbours, and PGS answered it with cancelling impulses of
// 10⁵–10⁸ pN and lost the contact. Along the bisector every row of a contact patch pushes the
// same way, and a crossed pair reads as a negative gap.
struct RowGeometry {
  Vec3 normal;
  double gap_um;
};

RowGeometry row_geometry(const Contact& c, const MechanicalModel& model) {
  if (c.a.kind != PrimitiveKind::triangle || c.b.kind != PrimitiveKind::triangle) {
    return {c.normal, c.gap_um};
  }
  const Vec3 m = outward_normal(model, c.a) - outward_normal(model, c.b);
  if (!(m.norm() > 1e-6)) return {c.normal, c.gap_um};  // faces parallel and alike: keep
  const Vec3 n = m.normalized();
  return {n, n.dot(c.b.point_um - c.a.point_um)};
}

}  // namespace

void append_contact_rows(const std::vector<Contact>& contacts, const MechanicalModel& model,
                         double contact_distance_um, std::vector<ConstraintRow>& rows) {
  for (const Contact& c : contacts) {
    const RowGeometry g = row_geometry(c, model);
    ConstraintRow row;
    row.kind = ConstraintKind::contact;
    row.free_violation = g.gap_um - contact_distance_um;
    row.residual_scale = 1.0;
    row.key = {static_cast<std::uint64_t>(c.a.component), static_cast<std::uint64_t>(c.a.primitive),
               static_cast<std::uint64_t>(c.b.component), static_cast<std::uint64_t>(c.b.primitive),
               0};
    add_side(c.a, -1.0, g.normal, model, row);
    add_side(c.b, +1.0, g.normal, model, row);
    // A row with no free DoF (e.g. a core node against a wall) cannot be corrected; it still
    // goes to the solver, whose certificate then reports the step infeasible if it is violated.
    rows.push_back(std::move(row));
  }
}

}  // namespace filosim
