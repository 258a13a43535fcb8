#include "collision/internal/gjk_pairs.h"

#include <algorithm>

#include <BulletCollision/CollisionShapes/btTriangleShape.h>

#include "collision/directional_depth.h"
#include "collision/internal/separation.h"
#include "geometry/closest_points.h"

namespace filosim {
namespace {

// GJK's points are good to ~1e-9 µm, not to the last bit: the "directly behind" test allows a
// projection this far off the closest point, relative to the distance.
constexpr double kLateral = 1e-6;
// EPA's separation leaves through the face when its direction is the outward normal to within
// EPA's accuracy (1 − cos of the angle).
constexpr double kThroughFace = 1e-6;

btTransform identity() {
  btTransform t;
  t.setIdentity();
  return t;
}

// btCapsuleShape lies along its local y axis, centred at the origin.
btTransform capsule_pose(const Capsule& c) {
  btTransform t = identity();
  t.setOrigin(to_bt(0.5 * (c.axis[0] + c.axis[1])));
  const Vec3 d = c.axis[1] - c.axis[0];
  if (d.norm() > 0.0) {
    const Quat q = Quat::FromTwoVectors(Vec3::UnitY(), d);
    t.setRotation(btQuaternion(q.x(), q.y(), q.z(), q.w()));
  }
  return t;
}

// The axis point of a capsule from a point on its surface and the unit direction out of it
// towards that surface point's partner (GJK's normal on B, pointing from B to the capsule).
void axis_point(const Capsule& c, const Vec3& surface_point, const Vec3& normal_on_b, Vec3* weights,
                Vec3* point) {
  const Vec3 centre = surface_point + c.radius_um * normal_on_b;
  const Vec3 d = c.axis[1] - c.axis[0];
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((centre - c.axis[0]).dot(d) / len2, 0.0, 1.0) : 0.0;
  *weights = Vec3(1.0 - t, t, 0.0);
  *point = (1.0 - t) * c.axis[0] + t * c.axis[1];
}

void triangle_point(const TriangleVertices& t, const Vec3& near, Vec3* weights, Vec3* point) {
  const auto c = closest_point_triangle(near, t[0], t[1], t[2]);
  *weights = c.barycentric;
  *point = c.point;
}

struct BulletTriangle {
  explicit BulletTriangle(const TriangleVertices& t)
      : shape(to_bt(t[0]), to_bt(t[1]), to_bt(t[2])) {
    shape.setMargin(0.0);
  }
  btTriangleShape shape;
};

// Where EPA's minimal separation does not leave through the triangle's face: the depth of the
// axis along the triangle's outward normal instead (contact.h).
void outward_depth(const Capsule& c, const TriangleVertices& t, const Vec3& outward,
                   PairGeometry* g) {
  const DirectionalDepth d = directional_depth(t, c.axis, outward);
  if (!d.found) return;
  g->weights_a = d.weights_b;
  g->point_a = d.point_b;
  g->weights_b = d.weights_a;
  g->point_b = d.point_a;
  g->normal = -outward;
}

}  // namespace

std::optional<PairGeometry> capsule_triangle(GjkQuery& gjk, const Capsule& capsule,
                                             const TriangleVertices& triangle, double alarm_um) {
  // GJK's distance is surface to surface: the axis must reach within the radius plus the alarm.
  if (certainly_apart(capsule.axis, triangle, alarm_um + capsule.radius_um)) return std::nullopt;
  const btCapsuleShape shape(capsule.radius_um, (capsule.axis[1] - capsule.axis[0]).norm());
  const BulletTriangle tri(triangle);
  const auto r = gjk.closest(shape, capsule_pose(capsule), tri.shape, identity(), alarm_um);
  if (!r.found) return std::nullopt;
  PairGeometry g;
  g.used_epa = r.used_epa;
  axis_point(capsule, r.point_on_a, r.normal_on_b, &g.weights_a, &g.point_a);
  triangle_point(triangle, r.point_on_b, &g.weights_b, &g.point_b);
  g.normal = -r.normal_on_b;
  const Vec3 outward = outward_normal(triangle);
  if (r.used_epa) {
    if (!(r.normal_on_b.dot(outward) > 1.0 - kThroughFace)) {
      outward_depth(capsule, triangle, outward, &g);
    }
  } else if (directly_behind(g.point_a, g.point_b, outward, kLateral)) {
    g.normal = r.normal_on_b;
  }
  return g;
}

std::optional<PairGeometry> triangle_convex(GjkQuery& gjk, const TriangleVertices& triangle,
                                            const btConvexShape& shape, const btTransform& pose,
                                            double alarm_um) {
  const BulletTriangle tri(triangle);
  const auto r = gjk.closest(tri.shape, identity(), shape, pose, alarm_um);
  if (!r.found) return std::nullopt;
  PairGeometry g;
  g.used_epa = r.used_epa;
  triangle_point(triangle, r.point_on_a, &g.weights_a, &g.point_a);
  g.point_b = r.point_on_b;
  g.normal = -r.normal_on_b;
  // The obstacle's point behind the triangle while the surfaces are apart: it reached into the
  // body through a neighbouring triangle. Where they overlap (a shape with a margin, a sphere's
  // is its radius, is sunk less than that), GJK's direction and negative distance are already
  // the penetration, and its point lies behind the triangle because it is sunk: flipping it
  // pulled a body pressed onto a sphere obstacle in (impulses of 1e8 pN).
  if (!r.used_epa && r.distance > 0.0 &&
      directly_behind(g.point_b, g.point_a, outward_normal(triangle), kLateral)) {
    g.normal = r.normal_on_b;
  }
  return g;
}

std::optional<PairGeometry> capsule_convex(GjkQuery& gjk, const Capsule& capsule,
                                           const btConvexShape& shape, const btTransform& pose,
                                           double alarm_um) {
  const btCapsuleShape cap(capsule.radius_um, (capsule.axis[1] - capsule.axis[0]).norm());
  const auto r = gjk.closest(cap, capsule_pose(capsule), shape, pose, alarm_um);
  if (!r.found) return std::nullopt;
  PairGeometry g;
  g.used_epa = r.used_epa;
  axis_point(capsule, r.point_on_a, r.normal_on_b, &g.weights_a, &g.point_a);
  g.point_b = r.point_on_b;
  g.normal = -r.normal_on_b;
  return g;
}

}  // namespace filosim
