#include "collision/contact_vtk.h"

namespace filosim {
namespace {

// Eigen's stream operator pads columns; VTK wants plain numbers.
std::ostream& put(std::ostream& out, const Vec3& v) {
  return out << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
}

}  // namespace

void write_contacts_vtk(std::ostream& out, const std::vector<Contact>& contacts) {
  out.precision(17);
  const std::size_t n = contacts.size();
  out << "# vtk DataFile Version 3.0\nfilosim contacts\nASCII\nDATASET POLYDATA\n";
  out << "POINTS " << 2 * n << " double\n";
  for (const Contact& c : contacts) {
    put(put(out, c.a.point_um), c.b.point_um);
  }
  out << "LINES " << n << ' ' << 3 * n << '\n';
  for (std::size_t i = 0; i < n; ++i) out << "2 " << 2 * i << ' ' << 2 * i + 1 << '\n';
  out << "POINT_DATA " << 2 * n << "\nNORMALS normal double\n";
  for (const Contact& c : contacts) {
    put(put(out, c.normal), c.normal);
  }
  out << "CELL_DATA " << n << "\nSCALARS gap_um double 1\nLOOKUP_TABLE default\n";
  for (const Contact& c : contacts) out << c.gap_um << '\n';
  out << "SCALARS pair_class int 1\nLOOKUP_TABLE default\n";
  for (const Contact& c : contacts) out << static_cast<int>(c.pair_class) << '\n';
  out << "SCALARS used_epa int 1\nLOOKUP_TABLE default\n";
  for (const Contact& c : contacts) out << (c.used_epa ? 1 : 0) << '\n';
}

}  // namespace filosim
