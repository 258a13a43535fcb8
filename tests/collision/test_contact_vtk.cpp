// The VTK debug export: a file ParaView reads, holding what the contacts hold.
#include <gtest/gtest.h>

#include <sstream>

#include "collision/contact_vtk.h"

namespace filosim {
namespace {

TEST(ContactVtk, PointsLinesNormalsAndGaps) {
  std::vector<Contact> contacts(2);
  contacts[0].a.point_um = Vec3(0, 0, 0);
  contacts[0].b.point_um = Vec3(0, 0, 0.25);
  contacts[0].gap_um = 0.25;
  contacts[1].a.point_um = Vec3(1, 2, 3);
  contacts[1].b.point_um = Vec3(1, 2, 2.9);
  contacts[1].normal = Vec3(0, 0, -1);
  contacts[1].gap_um = -0.05;
  contacts[1].pair_class = PairClass::obstacle;
  contacts[1].used_epa = true;
  std::ostringstream text;
  write_contacts_vtk(text, contacts);
  const std::string s = text.str();
  EXPECT_EQ(s.rfind("# vtk DataFile Version 3.0\n", 0), 0u);
  // The points read back exactly (17 digits).
  std::istringstream points(s.substr(s.find("POINTS 4 double\n") + 16));
  for (const Contact& c : contacts) {
    for (const Vec3& expected : {c.a.point_um, c.b.point_um}) {
      Vec3 p;
      points >> p.x() >> p.y() >> p.z();
      EXPECT_EQ(p, expected);
    }
  }
  EXPECT_NE(s.find("LINES 2 6\n2 0 1\n2 2 3\n"), std::string::npos);
  EXPECT_NE(s.find("NORMALS normal double\n0 0 1\n0 0 1\n0 0 -1\n0 0 -1\n"), std::string::npos);
  EXPECT_NE(s.find("SCALARS gap_um double 1\nLOOKUP_TABLE default\n0.25\n-0.05"),
            std::string::npos);
  EXPECT_NE(s.find("SCALARS pair_class int 1\nLOOKUP_TABLE default\n0\n4\n"), std::string::npos);
  EXPECT_NE(s.find("SCALARS used_epa int 1\nLOOKUP_TABLE default\n0\n1\n"), std::string::npos);
}

}  // namespace
}  // namespace filosim
