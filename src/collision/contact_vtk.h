#pragma once
// Debug export of one detection for ParaView: a legacy-format VTK polydata file with both closest
// points of every contact joined by a line, the normal on each point and the gap, pair class
// and EPA flag on each line. Kept in this module (io/ comes after it in the module order) and
// plain ASCII, so it can be written from anywhere the contacts are.
#include <string>
#include <vector>

#include "collision/contact.h"

namespace filosim {

/// Writes `contacts` to `out` as one VTK file (17 significant digits); the caller checks the
/// stream's state.
void write_contacts_vtk(std::ostream& out, const std::vector<Contact>& contacts);

}  // namespace filosim
