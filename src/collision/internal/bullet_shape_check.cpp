#include "collision/internal/bullet_shape_check.h"

#include <BulletCollision/Gimpact/btGImpactShape.h>
#include <btBulletCollisionCommon.h>

#include "collision/internal/bullet_mesh_check.h"

namespace filosim {
namespace {

constexpr int kMaxDepth = 64;
constexpr long kMaxConversions = 100000;

// What the importer casts a shape's struct to, by its shape type.
struct ShapeStruct {
  const char* kind;
  long bytes;
};

ShapeStruct shape_struct(int type) {
  switch (type) {
    case BOX_SHAPE_PROXYTYPE: return {"box", sizeof(btConvexInternalShapeData)};
    case SPHERE_SHAPE_PROXYTYPE: return {"sphere", sizeof(btConvexInternalShapeData)};
    case CAPSULE_SHAPE_PROXYTYPE: return {"capsule", sizeof(btCapsuleShapeData)};
    case CYLINDER_SHAPE_PROXYTYPE: return {"cylinder", sizeof(btCylinderShapeData)};
    case CONE_SHAPE_PROXYTYPE: return {"cone", sizeof(btConeShapeData)};
    case MULTI_SPHERE_SHAPE_PROXYTYPE: return {"multi-sphere", sizeof(btMultiSphereShapeData)};
    case CONVEX_HULL_SHAPE_PROXYTYPE: return {"convex hull", sizeof(btConvexHullShapeData)};
    case STATIC_PLANE_PROXYTYPE: return {"plane", sizeof(btStaticPlaneShapeData)};
    case TRIANGLE_MESH_SHAPE_PROXYTYPE: return {"triangle mesh", sizeof(btTriangleMeshShapeData)};
    case SCALED_TRIANGLE_MESH_SHAPE_PROXYTYPE:
      return {"scaled triangle mesh", sizeof(btScaledTriangleMeshShapeData)};
    case GIMPACT_SHAPE_PROXYTYPE: return {"GImpact mesh", sizeof(btGImpactMeshShapeData)};
    case COMPOUND_SHAPE_PROXYTYPE: return {"compound", sizeof(btCompoundShapeData)};
    default: return {"shape of a type filosim does not load", sizeof(btCollisionShapeData)};
  }
}

}  // namespace

void BulletShapeCheck::check(btCollisionShapeData* shape, const std::string& what) {
  conversions_ += conversions(shape, what, 0);
  if (conversions_ > kMaxConversions) {
    blocks_.fail("its compound shapes expand to more than " + std::to_string(kMaxConversions) +
                 " shapes");
  }
}

long BulletShapeCheck::conversions(btCollisionShapeData* shape, const std::string& what,
                                   int depth) {
  if (depth > kMaxDepth) {
    blocks_.fail(what + " is nested in compound shapes deeper than " + std::to_string(kMaxDepth));
  }
  if (const auto seen = checked_.find(shape); seen != checked_.end()) {
    if (seen->second < 0) blocks_.fail(what + " is a compound shape that holds itself");
    return seen->second;
  }
  checked_[shape] = -1;
  if (!blocks_.holds(shape, 1, what)) blocks_.fail(what + " is missing");
  const ShapeStruct type = shape_struct(shape->m_shapeType);
  blocks_.holds_bytes(shape, 1, type.bytes, what + " (a " + type.kind + ")");
  blocks_.check_name(shape->m_name, what);
  long count = 1;
  switch (shape->m_shapeType) {
    case COMPOUND_SHAPE_PROXYTYPE:
      count += children(*reinterpret_cast<btCompoundShapeData*>(shape), what, depth);
      break;
    case MULTI_SPHERE_SHAPE_PROXYTYPE: {
      const auto& spheres = *reinterpret_cast<const btMultiSphereShapeData*>(shape);
      const long n = spheres.m_localPositionArraySize;
      if (n < 1) blocks_.fail(what + " (a multi-sphere) has " + std::to_string(n) + " spheres");
      if (!blocks_.holds(spheres.m_localPositionArrayPtr, n, what + "'s spheres")) {
        blocks_.fail(what + " (a multi-sphere) has no array of its spheres");
      }
      break;
    }
    case CONVEX_HULL_SHAPE_PROXYTYPE: {
      const auto& hull = *reinterpret_cast<const btConvexHullShapeData*>(shape);
      const long n = hull.m_numUnscaledPoints;
      if (n < 1) blocks_.fail(what + " (a convex hull) has " + std::to_string(n) + " points");
      const bool floats = blocks_.holds(hull.m_unscaledPointsFloatPtr, n, what + "'s points");
      const bool doubles = blocks_.holds(hull.m_unscaledPointsDoublePtr, n, what + "'s points");
      if (!floats && !doubles) blocks_.fail(what + " (a convex hull) has no array of its points");
      break;
    }
    case TRIANGLE_MESH_SHAPE_PROXYTYPE:
      triangle_mesh(*reinterpret_cast<btTriangleMeshShapeData*>(shape), what);
      break;
    case SCALED_TRIANGLE_MESH_SHAPE_PROXYTYPE: {
      auto& mesh = reinterpret_cast<btScaledTriangleMeshShapeData*>(shape)->m_trimeshShapeData;
      triangle_mesh(mesh, what);
      break;
    }
    case GIMPACT_SHAPE_PROXYTYPE:
      check_bullet_mesh(reinterpret_cast<const btGImpactMeshShapeData*>(shape)->m_meshInterface,
                        blocks_, what);
      break;
    default: break;
  }
  checked_[shape] = count;
  return count;
}

long BulletShapeCheck::children(btCompoundShapeData& compound, const std::string& what, int depth) {
  const long n = compound.m_numChildShapes;
  if (n < 0) blocks_.fail(what + " (a compound) has " + std::to_string(n) + " children");
  if (n > 0 && !blocks_.holds(compound.m_childShapePtr, n, what + "'s children")) {
    blocks_.fail(what + " (a compound) has " + std::to_string(n) +
                 " children and no array of them");
  }
  long count = 0;
  for (long i = 0; i < n; ++i) {
    const std::string child = "child " + std::to_string(i + 1) + " of " + what;
    count += conversions(compound.m_childShapePtr[i].m_childShape, child, depth + 1);
    if (count > kMaxConversions) {
      blocks_.fail(what + " expands to more than " + std::to_string(kMaxConversions) + " shapes");
    }
  }
  return count;
}

void BulletShapeCheck::triangle_mesh(btTriangleMeshShapeData& mesh, const std::string& what) {
  check_bullet_mesh(mesh.m_meshInterface, blocks_, what);
  // Dropped, not checked: Bullet builds the tree from the checked mesh instead (a stored tree's
  // nodes name triangles that the importer never compares with the mesh), and filosim does not
  // use internal-edge maps.
  mesh.m_quantizedFloatBvh = nullptr;
  mesh.m_quantizedDoubleBvh = nullptr;
  mesh.m_triangleInfoMap = nullptr;
}

}  // namespace filosim
