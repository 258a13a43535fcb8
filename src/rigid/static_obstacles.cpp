#include "rigid/static_obstacles.h"

#include <btBulletDynamicsCommon.h>

#include "collision/bullet_file.h"
#include "collision/mesh_file.h"

namespace filosim::rigid {
namespace {

btVector3 bt(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

btTransform translation(const Vec3& t) {
  btTransform pose = btTransform::getIdentity();
  pose.setOrigin(bt(t));
  return pose;
}

}  // namespace

StaticObstacles::StaticObstacles(btDiscreteDynamicsWorld& world, const Scene& scene,
                                 int first_component, int collision_group, int collision_mask)
    : world_(world), group_(collision_group), mask_(collision_mask) {
  int component = first_component;
  const auto plane = [&](const Vec3& point, const Vec3& normal) {
    const Vec3 n = normal.normalized();
    shapes_.push_back(std::make_unique<btStaticPlaneShape>(bt(n), n.dot(point)));
    add(*shapes_.back(), btTransform::getIdentity(), component);
  };
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i, ++component) {
    const ObstacleSpec& o = scene.obstacles[i];
    switch (o.shape) {
      case ObstacleShape::plane: plane(o.point_um, o.normal); break;
      case ObstacleShape::box:
        shapes_.push_back(std::make_unique<btBoxShape>(bt(o.half_extents_um)));
        shapes_.back()->setMargin(0.0);  // exact half extents, as the FEM engine's box
        add(*shapes_.back(), translation(o.center_um), component);
        break;
      case ObstacleShape::sphere:
        shapes_.push_back(std::make_unique<btSphereShape>(o.radius_um));
        add(*shapes_.back(), translation(o.center_um), component);
        break;
      case ObstacleShape::mesh: {
        const TriangleSoup soup = read_triangle_mesh(o.file, o.where.key_path);
        meshes_.push_back(std::make_unique<btTriangleMesh>());
        for (const auto& t : soup.triangles) {
          meshes_.back()->addTriangle(bt(soup.vertices[t[0]]), bt(soup.vertices[t[1]]),
                                      bt(soup.vertices[t[2]]));
        }
        shapes_.push_back(std::make_unique<btBvhTriangleMeshShape>(meshes_.back().get(), true));
        add(*shapes_.back(), translation(o.offset_um), component);
        break;
      }
      case ObstacleShape::bullet:
        files_.push_back(std::make_unique<BulletFile>(o.file, o.where.key_path));
        for (const btCollisionObject* object : files_.back()->static_objects()) {
          add(*object->getCollisionShape(), translation(o.offset_um) * object->getWorldTransform(),
              component);
        }
        break;
    }
  }
  if (scene.info.walls) {
    for (int axis = 0; axis < 3; ++axis) {
      plane(scene.info.domain_min_um, Vec3::Unit(axis));
      plane(scene.info.domain_max_um, -Vec3::Unit(axis));
    }
  }
}

StaticObstacles::~StaticObstacles() {
  for (auto& b : bodies_) world_.removeRigidBody(b.get());
}

void StaticObstacles::add(const btCollisionShape& shape, const btTransform& pose, int component) {
  // Bullet takes shapes by non-const pointer but never changes a static body's shape.
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr,
                                                const_cast<btCollisionShape*>(&shape));
  info.m_startWorldTransform = pose;
  info.m_friction = 0.0;
  info.m_restitution = 0.0;
  bodies_.push_back(std::make_unique<btRigidBody>(info));
  bodies_.back()->setUserIndex(component);
  bodies_.back()->setUserIndex2(-1);
  world_.addRigidBody(bodies_.back().get(), group_, mask_);
}

}  // namespace filosim::rigid
