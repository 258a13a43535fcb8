#pragma once
// Triangle surfaces from OBJ and STL files, for `[[obstacle]] shape = "mesh"`. Coordinates are
// read as µm. Triangles keep the file's winding, which the obstacle takes as outward
// (counter-clockwise seen from outside, as both formats intend); OBJ polygons are split into
// fans. Bad input throws InputError naming the file and line (byte offset for binary STL).
#include <array>
#include <istream>
#include <string>
#include <vector>

#include "common/types.h"

namespace filosim {

struct TriangleSoup {
  std::vector<Vec3> vertices;                 ///< [µm]
  std::vector<std::array<int, 3>> triangles;  ///< vertex indices, outward CCW
};

/// By extension (.obj or .stl, any case). key_path names the scene key in messages.
TriangleSoup read_triangle_mesh(const std::string& path, const std::string& key_path = "");

/// `name` is what messages call the stream (its file name).
TriangleSoup read_obj(std::istream& in, const std::string& name, const std::string& key_path = "");
/// ASCII or binary STL (binary when the size is exactly 84 + 50 × the triangle count).
TriangleSoup read_stl(std::istream& in, const std::string& name, const std::string& key_path = "");

}  // namespace filosim
