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

}  // namespace

void append_contact_rows(const std::vector<Contact>& contacts, const MechanicalModel& model,
                         double contact_distance_um, std::vector<ConstraintRow>& rows) {
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const Contact& c = contacts[i];
    ConstraintRow row;
    row.kind = ConstraintKind::contact;
    row.source = static_cast<int>(i);
    row.free_violation = c.gap_um - contact_distance_um;
    row.residual_scale = 1.0;
    row.key = {static_cast<std::uint64_t>(c.a.component), static_cast<std::uint64_t>(c.a.primitive),
               static_cast<std::uint64_t>(c.b.component), static_cast<std::uint64_t>(c.b.primitive),
               0};
    add_side(c.a, -1.0, c.normal, model, row);
    add_side(c.b, +1.0, c.normal, model, row);
    // A row with no free DoF (e.g. a core node against a wall) cannot be corrected; it still
    // goes to the solver, whose certificate then reports the step infeasible if it is violated.
    rows.push_back(std::move(row));
  }
}

}  // namespace filosim
