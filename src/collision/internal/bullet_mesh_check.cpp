#include "collision/internal/bullet_mesh_check.h"

#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btScaledBvhTriangleMeshShape.h>
#include <BulletCollision/Gimpact/btGImpactShape.h>

#include <string>

namespace filosim {
namespace {

class MeshChecker {
 public:
  explicit MeshChecker(const SourceLocation& where) : where_(where) {}

  void check(const btStridingMeshInterfaceData& mesh) const {
    if (mesh.m_numMeshParts < 0 || !holds(mesh.m_meshPartsPtr, mesh.m_numMeshParts)) {
      fail("it claims " + std::to_string(mesh.m_numMeshParts) + " mesh parts and has none");
    }
    for (int p = 0; p < mesh.m_numMeshParts; ++p) check(mesh.m_meshPartsPtr[p]);
  }

 private:
  void check(const btMeshPartData& part) const {
    const long vertices = part.m_numVertices, triangles = part.m_numTriangles;
    if (vertices < 0 || triangles < 0) fail("a mesh part has a negative count");
    if (triangles == 0) return;
    const bool stored =
        part.m_vertices3f ? holds(part.m_vertices3f, vertices) : holds(part.m_vertices3d, vertices);
    if (!stored) fail("a mesh part has triangles but no vertices");
    const auto indices = [&](const auto* data, long per_element, const auto& index) {
      if (!holds(data, 3 * triangles / per_element)) {
        fail("a mesh part has triangles but no indices");
      }
      for (long i = 0; i < 3 * triangles; ++i) {
        const long v = index(data, i);
        if (v < 0 || v >= vertices) {
          fail("triangle " + std::to_string(i / 3) + " of a mesh part names vertex " +
               std::to_string(v) + " of " + std::to_string(vertices));
        }
      }
    };
    if (part.m_indices32) {
      indices(part.m_indices32, 1,
              [](const btIntIndexData* d, long i) { return long{d[i].m_value}; });
    } else if (part.m_3indices16) {
      indices(part.m_3indices16, 3, [](const btShortIntIndexTripletData* d, long i) {
        return long{static_cast<unsigned short>(d[i / 3].m_values[i % 3])};
      });
    } else if (part.m_3indices8) {
      indices(part.m_3indices8, 3, [](const btCharIndexTripletData* d, long i) {
        return long{d[i / 3].m_values[i % 3]};
      });
    } else if (part.m_indices16) {
      indices(part.m_indices16, 1, [](const btShortIntIndexData* d, long i) {
        return long{static_cast<unsigned short>(d[i].m_value)};
      });
    } else {
      fail("a mesh part has triangles but no indices");
    }
  }

  // Whether `data` can hold `count` elements: present where any are claimed. (How many the
  // parser's block behind it has is not known after parsing: the arrays' lengths go unchecked.)
  static bool holds(const void* data, long count) { return count == 0 || data != nullptr; }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(where_, "a triangle mesh of the .bullet file is damaged: " + what);
  }

  const SourceLocation& where_;
};

}  // namespace

void CheckedBulletFile::check_meshes(const SourceLocation& where) {
  const MeshChecker checker(where);
  for (int s = 0; s < m_collisionShapes.size(); ++s) {
    const auto* shape = reinterpret_cast<const btCollisionShapeData*>(m_collisionShapes[s]);
    switch (shape->m_shapeType) {
      case TRIANGLE_MESH_SHAPE_PROXYTYPE:
        checker.check(reinterpret_cast<const btTriangleMeshShapeData*>(shape)->m_meshInterface);
        break;
      case SCALED_TRIANGLE_MESH_SHAPE_PROXYTYPE:
        checker.check(reinterpret_cast<const btScaledTriangleMeshShapeData*>(shape)
                          ->m_trimeshShapeData.m_meshInterface);
        break;
      case GIMPACT_SHAPE_PROXYTYPE:
        checker.check(reinterpret_cast<const btGImpactMeshShapeData*>(shape)->m_meshInterface);
        break;
      default: break;
    }
  }
}

}  // namespace filosim
