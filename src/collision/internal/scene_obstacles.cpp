#include "collision/internal/scene_obstacles.h"

#include "collision/bullet_file.h"
#include "collision/internal/bullet_types.h"
#include "collision/mesh_file.h"

namespace filosim {
namespace {

btTransform translation(const Vec3& t) {
  btTransform pose = btTransform::getIdentity();
  pose.setOrigin(to_bt(t));
  return pose;
}

// Shapes are created with new, so Bullet's aligned operator delete frees them.
template <class Shape>
const Shape& kept(ObstacleSet& set, Shape* shape) {
  set.keep(std::shared_ptr<const Shape>(shape));
  return *shape;
}

void add_plane(ObstacleSet& set, const Vec3& point, const Vec3& normal) {
  const Vec3 n = normal.normalized();
  set.add_shape(kept(set, new btStaticPlaneShape(to_bt(n), n.dot(point))),
                btTransform::getIdentity());
}

void add_mesh(ObstacleSet& set, const ObstacleSpec& spec) {
  const TriangleSoup soup = read_triangle_mesh(spec.file, spec.where.key_path);
  auto* mesh = new btTriangleMesh();
  set.keep(std::shared_ptr<const btTriangleMesh>(mesh));
  for (const auto& t : soup.triangles) {
    mesh->addTriangle(to_bt(soup.vertices[t[0]]), to_bt(soup.vertices[t[1]]),
                      to_bt(soup.vertices[t[2]]));
  }
  set.add_shape(kept(set, new btBvhTriangleMeshShape(mesh, true)), translation(spec.offset_um));
}

void add_bullet_file(ObstacleSet& set, const ObstacleSpec& spec) {
  auto file = std::make_shared<const BulletFile>(spec.file, spec.where.key_path);
  set.keep(file);
  for (const btCollisionObject* object : file->static_objects()) {
    set.add_shape(*object->getCollisionShape(),
                  translation(spec.offset_um) * object->getWorldTransform());
  }
}

}  // namespace

void add_scene_obstacle(ObstacleSet& set, const ObstacleSpec& spec) {
  switch (spec.shape) {
    case ObstacleShape::plane: add_plane(set, spec.point_um, spec.normal); return;
    case ObstacleShape::box: {
      auto* box = new btBoxShape(to_bt(spec.half_extents_um));
      box->setMargin(0.0);  // keeps the half extents exact, corners sharp
      set.add_shape(kept(set, box), translation(spec.center_um));
      return;
    }
    case ObstacleShape::sphere:
      set.add_shape(kept(set, new btSphereShape(spec.radius_um)), translation(spec.center_um));
      return;
    case ObstacleShape::mesh: add_mesh(set, spec); return;
    case ObstacleShape::bullet: add_bullet_file(set, spec); return;
  }
}

void add_domain_walls(ObstacleSet& set, const Vec3& domain_min_um, const Vec3& domain_max_um) {
  for (int axis = 0; axis < 3; ++axis) {
    add_plane(set, domain_min_um, Vec3::Unit(axis));
    add_plane(set, domain_max_um, -Vec3::Unit(axis));
  }
}

}  // namespace filosim
