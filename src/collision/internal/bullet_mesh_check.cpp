#include "collision/internal/bullet_mesh_check.h"

namespace filosim {
namespace {

class PartChecker {
 public:
  PartChecker(const btMeshPartData& part, const BulletBlocks& blocks, std::string what)
      : part_(part), blocks_(blocks), what_(std::move(what)) {}

  void check() const {
    const long vertices = part_.m_numVertices, triangles = part_.m_numTriangles;
    if (vertices < 0 || triangles < 0) blocks_.fail(what_ + " has a negative count");
    // The importer copies the vertices by their count, with triangles or without.
    const bool floats = blocks_.holds(part_.m_vertices3f, vertices, what_ + "'s vertices");
    const bool doubles = blocks_.holds(part_.m_vertices3d, vertices, what_ + "'s vertices");
    // Bullet builds a mesh's tree (and a GImpact part's) past the end of an empty node array.
    if (triangles == 0) blocks_.fail(what_ + " has no triangles");
    if (!floats && !doubles) blocks_.fail(what_ + " has triangles but no vertices");
    bool indexed = indices(part_.m_indices32, 3 * triangles, 1,
                           [](const btIntIndexData* d, long i) { return long{d[i].m_value}; });
    indexed |=
        indices(part_.m_3indices16, triangles, 3, [](const btShortIntIndexTripletData* d, long i) {
          return long{static_cast<unsigned short>(d[i / 3].m_values[i % 3])};
        });
    indexed |=
        indices(part_.m_indices16, 3 * triangles, 1, [](const btShortIntIndexData* d, long i) {
          return long{static_cast<unsigned short>(d[i].m_value)};
        });
    // The importer reads the 8-bit triplets only where no other index array is set.
    if (!indexed) {
      indexed = indices(
          part_.m_3indices8, triangles, 3,
          [](const btCharIndexTripletData* d, long i) { return long{d[i / 3].m_values[i % 3]}; });
    }
    if (!indexed) blocks_.fail(what_ + " has triangles but no indices");
  }

 private:
  // Whether `data` (`elements` structs of `per_element` indices each) is set; fails where it does
  // not hold them or names a vertex the part does not have.
  template <typename T, typename Index>
  bool indices(const T* data, long elements, long per_element, const Index& index) const {
    if (!blocks_.holds(data, elements, what_ + "'s indices")) return false;
    const long vertices = part_.m_numVertices;
    for (long i = 0; i < elements * per_element; ++i) {
      const long v = index(data, i);
      if (v < 0 || v >= vertices) {
        blocks_.fail("triangle " + std::to_string(i / 3 + 1) + " of " + what_ + " names vertex " +
                     std::to_string(v) + " of " + std::to_string(vertices));
      }
    }
    return true;
  }

  const btMeshPartData& part_;
  const BulletBlocks& blocks_;
  const std::string what_;
};

}  // namespace

void check_bullet_mesh(const btStridingMeshInterfaceData& mesh, const BulletBlocks& blocks,
                       const std::string& what) {
  const long parts = mesh.m_numMeshParts;
  if (parts < 1) blocks.fail(what + " has " + std::to_string(parts) + " mesh parts");
  if (!blocks.holds(mesh.m_meshPartsPtr, parts, what + "'s mesh parts")) {
    blocks.fail(what + " has " + std::to_string(parts) + " mesh parts and no array of them");
  }
  for (long p = 0; p < parts; ++p) {
    PartChecker(mesh.m_meshPartsPtr[p], blocks,
                "mesh part " + std::to_string(p + 1) + " of " + what)
        .check();
  }
}

}  // namespace filosim
