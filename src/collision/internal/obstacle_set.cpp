#include "collision/internal/obstacle_set.h"

#include <algorithm>
#include <map>
#include <set>
#include <span>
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
    for (int i = 0; i < 3; ++i) p.face.vertices[i] = from_bt(pose_(v[i]));
    out_->push_back(p);
  }

 private:
  btTransform pose_;
  std::vector<ObstacleSet::Piece>* out_;
};

// A convex fold: the neighbour bends away behind the face's plane by more than this angle
// [rad]; less is flat (faces of one side, rounded by the file's digits).
constexpr double kFold = 1e-6;

using Point = std::array<double, 3>;
Point key(const Vec3& x) { return {x.x(), x.y(), x.z()}; }

// Each face's neighbour across each edge (faces meet where their vertices are equal, as in an
// OBJ's shared vertices or an STL's repeated ones) and which vertices are on a convex fold or
// a border (MeshFace).
void describe_rims(std::span<ObstacleSet::Piece> faces) {
  std::map<std::pair<Point, Point>, std::vector<std::pair<std::size_t, int>>> edges;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const TriangleVertices& v = faces[f].face.vertices;
    for (int i = 0; i < 3; ++i) {
      const Point a = key(v[i]), b = key(v[(i + 1) % 3]);
      edges[std::minmax(a, b)].emplace_back(f, i);
    }
  }
  std::set<Point> sharp;
  for (const auto& [points, sides] : edges) {
    for (const auto& [f, i] : sides) {
      MeshFace& face = faces[f].face;
      const Vec3 a = face.vertices[i], e = (face.vertices[(i + 1) % 3] - a).normalized();
      const Vec3 outward = outward_normal(face.vertices);
      bool fold = sides.size() == 1;  // a border
      Vec3 beyond = Vec3::Zero();
      for (const auto& [g, j] : sides) {
        if (g == f) continue;
        const Vec3 d = faces[g].face.vertices[(j + 2) % 3] - a;  // its vertex off the edge
        const Vec3 across = d - d.dot(e) * e;
        if (!(across.norm() > 0.0)) continue;
        beyond = across.normalized();
        fold = fold || outward.dot(beyond) < -kFold;
      }
      face.beyond[static_cast<std::size_t>(i)] = beyond;
      if (fold) {
        sharp.insert(points.first);
        sharp.insert(points.second);
      }
    }
  }
  for (ObstacleSet::Piece& p : faces) {
    for (int i = 0; i < 3; ++i) {
      p.face.sharp_vertex[static_cast<std::size_t>(i)] = sharp.count(key(p.face.vertices[i])) > 0;
    }
  }
  // The convex folds around each face: faces sharing a vertex, each behind the other's plane.
  std::map<Point, std::vector<std::size_t>> at_vertex;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    for (const Vec3& v : faces[f].face.vertices) at_vertex[key(v)].push_back(f);
  }
  const auto behind = [](const MeshFace& a, const MeshFace& b) {  // b's vertices vs a's plane
    const Vec3 n = outward_normal(a.vertices);
    double lowest = 0.0, size = 0.0;
    for (const Vec3& v : b.vertices) {
      lowest = std::min(lowest, n.dot(v - a.vertices[0]));
      size = std::max(size, (v - a.vertices[0]).norm());
    }
    return lowest < -kFold * size;
  };
  for (std::size_t f = 0; f < faces.size(); ++f) {
    MeshFace& face = faces[f].face;
    for (const Vec3& v : face.vertices) {
      for (const std::size_t g : at_vertex[key(v)]) {
        const MeshFace& other = faces[g].face;
        if (g == f || !behind(face, other) || !behind(other, face)) continue;
        const Vec3 n = outward_normal(other.vertices);
        const Vec4 plane(n.x(), n.y(), n.z(), n.dot(other.vertices[0]));
        const bool known = std::any_of(face.folds.begin(), face.folds.end(), [&](const Vec4& q) {
          return (q - plane).cwiseAbs().maxCoeff() < kFold * (1.0 + std::abs(plane.w()));
        });
        if (!known) face.folds.push_back(plane);
      }
    }
  }
}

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
    const std::size_t first = pieces_.size();
    TriangleCollector collect(world, &pieces_);
    static_cast<const btConcaveShape&>(shape).processAllTriangles(&collect, lo - pad, hi + pad);
    describe_rims(std::span(pieces_).subspan(first));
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
  if (!p.convex) return expanded_box(p.face.vertices, expand);
  btVector3 lo, hi;
  p.convex->getAabb(pose(p), lo, hi);
  const btVector3 e(expand, expand, expand);
  return btDbvtVolume::FromMM(lo - e, hi + e);
}

}  // namespace filosim
