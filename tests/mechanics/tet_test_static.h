#pragma once
// Linear static solutions with a body's rest stiffness, for closed-form comparisons (patch
// test, cantilever): K_ff u_f = f_f − K_fc u_c, the core nodes' displacements prescribed.
#include "mechanics/tet_body.h"

namespace filosim::test {

/// body: at rest. prescribed: 3n displacements, read at the core nodes [µm]; load: 3n nodal
/// forces, read at the free nodes [pN]. Returns the 3n displacement [µm].
VecX solve_linear_static(const TetBody& body, const VecX& prescribed, const VecX& load);

}  // namespace filosim::test
