#pragma once
// The pieces of one static obstacle component, taken from ordinary Bullet shapes: convex shapes
// (queried by GJK), triangles of concave shapes (a static btDbvt of them, since GJK takes no
// concave shape) and planes (analytic). Compound shapes contribute their children. This is the
// one path for the scene's [[obstacle]] shapes, the objects of .bullet files and a Bullet user's
// own btCollisionObject.
#include <memory>
#include <vector>

#include <btBulletCollisionCommon.h>

#include "collision/internal/pair_geometry.h"
#include "collision/internal/plane_pairs.h"
#include "collision/internal/primitive_tree.h"

namespace filosim {

class ObstacleSet {
 public:
  ObstacleSet() = default;
  ObstacleSet(const ObstacleSet&) = delete;
  ObstacleSet& operator=(const ObstacleSet&) = delete;
  /// Releases what was kept in reverse order, so a shape goes before the mesh it reads.
  ~ObstacleSet() {
    while (!owners_.empty()) owners_.pop_back();
  }

  /// A convex shape at a pose, or (convex == nullptr) a triangle fixed in the world.
  struct Piece {
    const btConvexShape* convex = nullptr;
    const btCollisionObject* object = nullptr;  ///< convex pose = object's pose · local
    btTransform local = btTransform::getIdentity();
    MeshFace face{};  ///< a triangle: world coordinates, outward by its winding
  };

  /// Adds the pieces of a shape fixed at `pose` in the world. Throws std::invalid_argument for a
  /// shape kind that has neither a convex support function nor triangles (soft bodies, ...).
  void add_shape(const btCollisionShape& shape, const btTransform& pose);
  /// Adds an object the caller keeps alive: its convex pieces follow the object's world
  /// transform at every refresh(); triangles and planes are taken at its pose now.
  void add_object(const btCollisionObject& object);
  /// Keeps something the pieces point into alive as long as this set.
  void keep(std::shared_ptr<const void> owner) { owners_.push_back(std::move(owner)); }

  /// Pieces in the tree (convex and triangles), then planes: primitive ids of a contact's
  /// obstacle side are indices into pieces() for p < pieces().size(), else planes().
  const std::vector<Piece>& pieces() const { return pieces_; }
  const std::vector<Plane>& planes() const { return planes_; }
  /// Whether primitive p is the face of a mesh (a triangle, not a convex piece or a plane).
  bool is_face(int p) const {
    return p < static_cast<int>(pieces_.size()) && !pieces_[static_cast<std::size_t>(p)].convex;
  }
  int primitive_count() const { return static_cast<int>(pieces_.size() + planes_.size()); }
  /// Whether a piece follows a caller's object, so the tree is refitted at every detection.
  bool follows_objects() const { return follows_objects_; }

  btTransform pose(const Piece& p) const;
  btDbvtVolume volume(int piece, double expand) const;

 private:
  void walk(const btCollisionShape& shape, const btTransform& local,
            const btCollisionObject* object, const btTransform& object_pose);

  std::vector<Piece> pieces_;
  std::vector<Plane> planes_;
  std::vector<std::shared_ptr<const void>> owners_;
  bool follows_objects_ = false;
};

}  // namespace filosim
