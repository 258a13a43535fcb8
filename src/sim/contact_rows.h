#pragma once
// Contact records (collision/contact.h, the step's set: collision/contact_set.h) as Signorini
// rows (docs/architecture.md, "Contacts"): for a contact between points p_a and p_b with normal
// n from a to b, δ = n·(p_b − p_a) − (r_a + r_b) − contact_distance, so the row's entries are
// +n·w on b's nodes and −n·w on a's (translational DoFs; a driven core node or an obstacle
// contributes nothing). Row k of those appended has source k: its record's index.
#include <vector>

#include "collision/contact.h"
#include "mechanics/constraint_row.h"
#include "sim/mechanical_model.h"

namespace filosim {

void append_contact_rows(const std::vector<Contact>& contacts, const MechanicalModel& model,
                         double contact_distance_um, std::vector<ConstraintRow>& rows);

}  // namespace filosim
