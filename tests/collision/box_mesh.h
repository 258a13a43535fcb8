#pragma once
// Test geometry: the surface of an axis-aligned box as a triangle mesh, each side split into
// n × n squares of two triangles (12 n² faces, outward counter-clockwise), written as the
// files of `[[obstacle]] shape = "mesh"`: OBJ with shared vertices, STL in ASCII or binary.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "common/types.h"

namespace filosim::test {

using Face = std::array<Vec3, 3>;

std::vector<Face> box_surface(const Vec3& lo, const Vec3& hi, int n);

/// `format`: "obj", "stl-ascii" or "stl-binary" (float coordinates: use values exact in float).
void write_mesh_file(const std::filesystem::path& path, const std::string& format,
                     const std::vector<Face>& faces);

}  // namespace filosim::test
