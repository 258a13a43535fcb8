#include "collision/internal/obstacle_set.h"

#include <stdexcept>
#include <string>

#include "collision/internal/bullet_types.h"

namespace filosim {
namespace {

// Collects the triangles of a concave shape in world coordinates.
class TriangleCollector : public btTriangleCallback {
 public:
  TriangleCollector(const btTransform& pose, std::vector<ObstacleSet::Piece>* out)
      : pose_(pose), out_(out) {}
  void processTriangle(btVector3* v, int, int) override {
    ObstacleSet::Piece p;
    for (int i = 0; i < 3; ++i) p.triangle[i] = from_bt(pose_(v[i]));
    out_->push_back(p);
  }

 private:
  btTransform pose_;
  std::vector<ObstacleSet::Piece>* out_;
};

}  // namespace

void ObstacleSet::add_shape(const btCollisionShape& shape, const btTransform& pose) {
  walk(shape, btTransform::getIdentity(), nullptr, pose);
}

void ObstacleSet::add_object(const btCollisionObject& object) {
  walk(*object.getCollisionShape(), btTransform::getIdentity(), &object,
       object.getWorldTransform());
}

void ObstacleSet::walk(const btCollisionShape& shape, const btTransform& local,
                       const btCollisionObject* object, const btTransform& object_pose) {
  const btTransform world = object_pose * local;
  if (shape.getShapeType() == STATIC_PLANE_PROXYTYPE) {
    // Bullet's plane: n·x = c in local coordinates, the solid behind it.
    const auto& plane = static_cast<const btStaticPlaneShape&>(shape);
    const btVector3 n = plane.getPlaneNormal();
    planes_.push_back(
        {from_bt(world(n * plane.getPlaneConstant())), from_bt(world.getBasis() * n).normalized()});
  } else if (shape.isCompound()) {
    const auto& compound = static_cast<const btCompoundShape&>(shape);
    for (int i = 0; i < compound.getNumChildShapes(); ++i) {
      walk(*compound.getChildShape(i), local * compound.getChildTransform(i), object, object_pose);
    }
  } else if (shape.isConvex()) {
    Piece p;
    p.convex = static_cast<const btConvexShape*>(&shape);
    p.object = object;
    p.local = object ? local : world;
    pieces_.push_back(p);
    follows_objects_ = follows_objects_ || object != nullptr;
  } else if (shape.isConcave()) {
    btVector3 lo, hi;
    shape.getAabb(btTransform::getIdentity(), lo, hi);
    const btVector3 pad(1, 1, 1);
    TriangleCollector collect(world, &pieces_);
    static_cast<const btConcaveShape&>(shape).processAllTriangles(&collect, lo - pad, hi + pad);
  } else {
    throw std::invalid_argument(std::string("obstacle shape '") + shape.getName() +
                                "' is neither convex, concave, compound nor a plane");
  }
}

btTransform ObstacleSet::pose(const Piece& p) const {
  return p.object ? p.object->getWorldTransform() * p.local : p.local;
}

btDbvtVolume ObstacleSet::volume(int piece, double expand) const {
  const Piece& p = pieces_[static_cast<std::size_t>(piece)];
  if (!p.convex) return expanded_box(p.triangle, expand);
  btVector3 lo, hi;
  p.convex->getAabb(pose(p), lo, hi);
  const btVector3 e(expand, expand, expand);
  return btDbvtVolume::FromMM(lo - e, hi + e);
}

}  // namespace filosim
