#pragma once
// The scene's obstacles and walls as static bodies of the rigid world, built from the same
// [[obstacle]] entries the FEM engine's proximity layer reads (planes, boxes, spheres, OBJ/STL
// meshes, .bullet files) and numbered the same way: each entry one component, the walls one
// more.
#include <memory>
#include <vector>

#include "scene/scene.h"

class btCollisionShape;
class btDiscreteDynamicsWorld;
class btRigidBody;
class btTriangleMesh;
class btTransform;

namespace filosim {
class BulletFile;
}

namespace filosim::rigid {

class StaticObstacles {
 public:
  /// Adds every obstacle (and the walls when scene.info.walls) to `world`; the first gets
  /// component id `first_component`. Throws InputError for unreadable obstacle files.
  StaticObstacles(btDiscreteDynamicsWorld& world, const Scene& scene, int first_component,
                  int collision_group, int collision_mask);
  ~StaticObstacles();
  StaticObstacles(const StaticObstacles&) = delete;
  StaticObstacles& operator=(const StaticObstacles&) = delete;

 private:
  void add(const btCollisionShape& shape, const btTransform& pose, int component);

  btDiscreteDynamicsWorld& world_;
  int group_, mask_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btTriangleMesh>> meshes_;
  std::vector<std::unique_ptr<BulletFile>> files_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
};

}  // namespace filosim::rigid
