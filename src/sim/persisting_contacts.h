#pragma once
// Contacts that persist through the free motion (docs/architecture.md, "Contacts").
//
// Detection runs on the free positions, and it reports a pair only while its surfaces are within
// alarm_distance (collision/contact.h): a point pushed further into the other body than that is
// not seen. The free motion of a quasi-static body does exactly that. With masses floored at a
// small fraction of h²K and little damping, a body alone relaxes in one step to the shape it
// would have without the contact, so every pressed patch springs back into its partner by its
// whole indentation, far beyond the alarm distance once the contact force is large: the patch's
// centre then has no rows, PGS converges on the rim alone, and the surfaces sink into each other
// (the Hertz test's spheres did, by 0.05 um at δ = 0.14 um with alarm_distance 0.05 um).
//
// The pairs found at the start of the step, on the corrected, non-penetrating positions of the
// last step, are kept: every pair the free motion can carry out of sight was close there. Those
// the detection on the free positions did not report again are moved to the free positions with
// their barycentric weights and normal, which is the contact's linearisation about the start of
// the step: δ = n·(p_b − p_a) − (r_a + r_b) at the free positions.
#include <vector>

#include "collision/contact.h"
#include "sim/mechanical_model.h"

namespace filosim {

/// Appends to `contacts` (detected on the model's current, free positions) each contact of
/// `held` (detected at the start of the step) whose pair of primitives is not among them, with
/// its points and gap evaluated at the current positions.
void add_persisting_contacts(const std::vector<Contact>& held, const MechanicalModel& model,
                             std::vector<Contact>& contacts);

}  // namespace filosim
