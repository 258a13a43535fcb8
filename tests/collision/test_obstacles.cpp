// Obstacles of every kind against a body and a chain: plane and walls (analytic), box and
// sphere (GJK), OBJ/STL meshes (a static tree of triangles) and a .bullet file written here by
// Bullet's serializer. Expected gaps come from closed forms or from the oracle over the
// obstacle's faces.
#include <gtest/gtest.h>

#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <btBulletCollisionCommon.h>

#include <fstream>
#include <functional>
#include <map>

#include "collision/bullet_file.h"
#include "collision/proximity_layer.h"
#include "common/error.h"
#include "oracle.h"
#include "test_shapes.h"

namespace filosim {
namespace {

constexpr double kAlarm = 0.3;
constexpr double kRadius = 0.15;

std::string temp_file(const std::string& name) { return ::testing::TempDir() + "filosim_" + name; }

// A body and a chain (cells 1 and 2) and one obstacle; contacts keyed by (component, primitive).
struct Scenario {
  test::TestBody body = test::ellipsoid_body(2, Vec3(1.5, 1.2, 1.0), Vec3::Zero());
  // Down the body's +x side to just above z = −1, the level of its bottom.
  Mat3X chain =
      test::straight_chain(Vec3(1.7, -0.6, 0.2), Vec3(0.05, 0.3, -1).normalized(), 11, 0.1);

  oracle::Triangle triangle(int t) const {
    const auto& f = body.surface.triangles;
    return {body.positions.col(f(0, t)), body.positions.col(f(1, t)), body.positions.col(f(2, t))};
  }
};

using Gap = std::function<double(const oracle::Triangle&)>;          // body triangle → gap
using SegmentGap = std::function<double(const Vec3&, const Vec3&)>;  // chain segment → gap

// Every primitive the expectation puts within the alarm distance has exactly that gap (per
// obstacle primitive, the smallest over them: one contact per obstacle piece).
struct Checked {
  int body = 0;   ///< body triangles compared
  int chain = 0;  ///< chain segments compared
};

Checked expect_gaps(const Scenario& s, const std::vector<Contact>& contacts, int body_id,
                    int chain_id, const Gap& body_gap, const SegmentGap& chain_gap,
                    double tolerance) {
  Checked checked;
  std::map<std::pair<int, int>, double> smallest;
  for (const Contact& c : contacts) {
    EXPECT_EQ(c.pair_class, PairClass::obstacle);
    EXPECT_EQ(c.b.kind, PrimitiveKind::obstacle);
    EXPECT_EQ(c.b.node_count, 0);
    const auto key = std::pair{c.a.component, c.a.primitive};
    const auto it = smallest.find(key);
    smallest[key] = it == smallest.end() ? c.gap_um : std::min(it->second, c.gap_um);
  }
  const auto check = [&](int component, int primitive, double expected, int* count) {
    const auto it = smallest.find({component, primitive});
    if (expected < kAlarm - 1e-6) {
      ASSERT_NE(it, smallest.end()) << "primitive " << primitive << " at gap " << expected;
      EXPECT_NEAR(it->second, expected, tolerance) << "primitive " << primitive;
      ++*count;
    } else if (it != smallest.end()) {
      EXPECT_GT(it->second, kAlarm - 1e-6);
    }
  };
  for (int t = 0; t < s.body.surface.triangles.cols(); ++t) {
    check(body_id, t, body_gap(s.triangle(t)), &checked.body);
  }
  for (int k = 0; k + 1 < s.chain.cols(); ++k) {
    check(chain_id, k, chain_gap(s.chain.col(k), s.chain.col(k + 1)), &checked.chain);
  }
  return checked;
}

void expect_both_checked(const Checked& c, const std::string& what) {
  EXPECT_GT(c.body, 2) << what;
  EXPECT_GT(c.chain, 0) << what;
}

// Runs the setup moved by `shift` against one obstacle spec.
std::vector<Contact> detect_with(Scenario& s, const ObstacleSpec& spec, const Vec3& shift,
                                 int* body, int* chain) {
  s.body.positions.colwise() += shift;
  s.chain.colwise() += shift;
  ProximityLayer layer({kAlarm, {false, false, false, false, true}});
  *body = layer.add_body(1, s.body.surface, s.body.positions);
  *chain = layer.add_chain(2, kRadius, s.chain);
  layer.add_obstacle(spec);
  return layer.detect();
}

// The 12 outward triangles of an axis-aligned box.
std::vector<oracle::Triangle> box_faces(const Vec3& c, const Vec3& h) {
  const auto corner = [&](int i) {
    return Vec3(c.x() + (i & 1 ? h.x() : -h.x()), c.y() + (i & 2 ? h.y() : -h.y()),
                c.z() + (i & 4 ? h.z() : -h.z()));
  };
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::vector<oracle::Triangle> out;
  for (const auto& q : quads) {
    out.push_back({corner(q[0]), corner(q[1]), corner(q[2])});
    out.push_back({corner(q[0]), corner(q[2]), corner(q[3])});
  }
  return out;
}

double min_over(const std::vector<oracle::Triangle>& faces,
                const std::function<double(const oracle::Triangle&)>& f) {
  double m = INFINITY;
  for (const auto& face : faces) m = std::min(m, f(face));
  return m;
}

TEST(Obstacles, PlaneAndWallsAreAnalytic) {
  Scenario s;
  ObstacleSpec plane;
  plane.shape = ObstacleShape::plane;
  plane.point_um = Vec3(0, 0, -1.1);
  plane.normal = Vec3(0.1, 0, 1).normalized();
  int body = 0, chain = 0;
  const auto contacts = detect_with(s, plane, Vec3::Zero(), &body, &chain);
  const auto height = [&](const Vec3& x) { return plane.normal.dot(x - plane.point_um); };
  const Checked checked = expect_gaps(
      s, contacts, body, chain,
      [&](const oracle::Triangle& t) {
        return std::min({height(t[0]), height(t[1]), height(t[2])});
      },
      [&](const Vec3& a, const Vec3& b) { return std::min(height(a), height(b)) - kRadius; },
      1e-12);
  expect_both_checked(checked, "plane");

  // Walls: the chain reaches towards the domain's x-max face, the body sits near its z-min.
  ProximityLayer layer({kAlarm, {false, false, false, false, true}});
  const Vec3 lo(-2, -2, -1.15), hi(2.05, 2, 2);
  const int b = layer.add_body(1, s.body.surface, s.body.positions);
  const int c = layer.add_chain(2, kRadius, s.chain);
  layer.add_walls(lo, hi);
  int near_max_x = 0, near_min_z = 0;
  for (const Contact& k : layer.detect()) {
    // The wall is the one whose inward normal is −n; the gap is the height above it.
    Eigen::Index axis = 0;
    k.normal.cwiseAbs().maxCoeff(&axis);
    ASSERT_NEAR(std::abs(k.normal[axis]), 1.0, 1e-15);
    const double p = k.a.point_um[axis];
    const double expected = (k.normal[axis] < 0 ? p - lo[axis] : hi[axis] - p) - k.a.radius_um;
    EXPECT_NEAR(k.gap_um, expected, 1e-12);
    near_max_x += k.a.component == c && k.normal.x() > 0.99;
    near_min_z += k.a.component == b && k.normal.z() < -0.99;
  }
  EXPECT_GT(near_max_x, 0);
  EXPECT_GT(near_min_z, 0);
}

TEST(Obstacles, BoxByGjk) {
  const Vec3 centre(0.4, 0.1, -1.75), half(1.5, 1.0, 0.7);
  ObstacleSpec box;
  box.shape = ObstacleShape::box;
  box.center_um = centre;
  box.half_extents_um = half;
  Scenario s;
  int body = 0, chain = 0;
  const auto contacts = detect_with(s, box, Vec3(0, 0, 0.02), &body, &chain);
  const auto faces = box_faces(centre, half);
  const Checked checked = expect_gaps(
      s, contacts, body, chain,
      [&](const oracle::Triangle& t) {
        return min_over(faces,
                        [&](const auto& f) { return oracle::triangle_triangle(t, f).distance; });
      },
      [&](const Vec3& a, const Vec3& b) {
        return min_over(faces,
                        [&](const auto& f) { return oracle::segment_triangle(a, b, f).distance; }) -
               kRadius;
      },
      1e-6);
  expect_both_checked(checked, "box");
}

TEST(Obstacles, SpheresByGjk) {
  // Above the body's top, and beside the chain.
  Checked both;
  for (const auto& [centre, radius] :
       {std::pair{Vec3(0, 0, 1.95), 0.8}, {Vec3(2.3, -0.6, -0.4), 0.4}}) {
    ObstacleSpec sphere;
    sphere.shape = ObstacleShape::sphere;
    sphere.center_um = centre;
    sphere.radius_um = radius;
    Scenario t;
    int body = 0, chain = 0;
    const auto contacts = detect_with(t, sphere, Vec3::Zero(), &body, &chain);
    const Checked checked = expect_gaps(
        t, contacts, body, chain,
        [&](const oracle::Triangle& tri) {
          return oracle::point_triangle(sphere.center_um, tri).distance - sphere.radius_um;
        },
        [&](const Vec3& a, const Vec3& b) {
          return oracle::point_segment(sphere.center_um, a, b).distance - sphere.radius_um -
                 kRadius;
        },
        1e-6);
    both.body += checked.body;
    both.chain += checked.chain;
  }
  expect_both_checked(both, "spheres");
}

// A body sunk into a sphere obstacle: the sphere's margin is its radius, so GJK measures the
// sinking without EPA, and its point on the sphere lies behind the body's triangle because it
// is sunk. Every row still has the signed distance and pushes the body out: a triangle of the
// body's flat bottom face-on over the sphere's top (where that point is directly behind the
// triangle, which used to flip the row), and the triangles of a sunk ellipsoid.
TEST(Obstacles, ABodySunkIntoASphereIsPushedOut) {
  const double radius = 3.0;
  Surface flat;
  flat.triangles = Mat3Xi(3, 1);
  flat.triangles.col(0) = Vec3i(0, 2, 1);  // facing down
  flat.triangle_tet = {0};
  flat.nodes = {0, 1, 2};
  Mat3X bottom(3, 3);
  bottom << -0.3, 0.3, 0.0, -0.2, -0.2, 0.3, 0.0, 0.0, 0.0;
  Scenario s;
  for (const double sunk : {0.05, 0.2}) {
    const Vec3 centre(0.2, -0.1, -1.0 - radius + sunk);
    ObstacleSpec sphere;
    sphere.shape = ObstacleShape::sphere;
    sphere.center_um = centre;
    sphere.radius_um = radius;
    ProximityLayer layer({kAlarm, {false, false, false, false, true}});
    const int ellipsoid = layer.add_body(1, s.body.surface, s.body.positions);
    const Mat3X face_on = bottom.colwise() + Vec3(centre.x(), centre.y(), -1.0);
    const int triangle = layer.add_body(2, flat, face_on);
    layer.add_obstacle(sphere);
    int below = 0;
    for (const Contact& c : layer.detect()) {
      const oracle::Triangle t =
          c.a.component == ellipsoid
              ? s.triangle(c.a.primitive)
              : oracle::Triangle{face_on.col(0), face_on.col(2), face_on.col(1)};
      const auto closest = oracle::point_triangle(centre, t);
      EXPECT_NEAR(c.gap_um, closest.distance - radius, 1e-6) << c.a.component << " " << sunk;
      EXPECT_GT(c.normal.dot(centre - c.a.point_um), 0.0) << c.a.component << " " << sunk;
      if (c.a.component == triangle) {
        EXPECT_NEAR(c.gap_um, -sunk, 1e-9);
        EXPECT_LT((c.normal - Vec3(0, 0, -1)).norm(), 1e-9);
        ++below;
      }
    }
    EXPECT_EQ(below, 1) << sunk;
  }
}

// The box of BoxByGjk as a triangle mesh file, in `format`.
void write_box_mesh(const std::string& path, const std::string& format, const Vec3& c,
                    const Vec3& h) {
  const auto faces = box_faces(c, h);
  std::ofstream out(path, std::ios::binary);
  if (format == "obj") {
    for (const auto& f : faces) {
      for (const auto& v : f) out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
    }
    for (int i = 0; i < static_cast<int>(faces.size()); ++i) {
      out << "f " << 3 * i + 1 << "/1 " << 3 * i + 2 << "//2 " << -(34 - 3 * i) << "\n";
    }
  } else if (format == "stl-ascii") {
    out << "solid box\n";
    for (const auto& f : faces) {
      out << " facet normal 0 0 0\n  outer loop\n";
      for (const auto& v : f) out << "   vertex " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
      out << "  endloop\n endfacet\n";
    }
    out << "endsolid box\n";
  } else {
    out << std::string(80, ' ');
    const std::uint32_t n = static_cast<std::uint32_t>(faces.size());
    out.write(reinterpret_cast<const char*>(&n), 4);
    for (const auto& f : faces) {
      float data[12] = {0, 0, 0};
      for (int k = 0; k < 3; ++k) {
        for (int d = 0; d < 3; ++d) data[3 + 3 * k + d] = static_cast<float>(f[k][d]);
      }
      out.write(reinterpret_cast<const char*>(data), sizeof data);
      out.write("\0\0", 2);
    }
  }
}

TEST(Obstacles, TriangleMeshesFromObjAndStl) {
  // Values exact in float, so the binary STL holds the same box.
  const Vec3 centre(0.5, 0.25, -1.75), half(1.5, 1.0, 0.75);
  const auto faces = box_faces(centre, half);
  for (const std::string format : {"obj", "stl-ascii", "stl-binary"}) {
    const std::string path = temp_file("box_" + format + (format == "obj" ? ".obj" : ".stl"));
    write_box_mesh(path, format, centre - Vec3(0, 0, 1), half);
    ObstacleSpec mesh;
    mesh.shape = ObstacleShape::mesh;
    mesh.file = path;
    mesh.offset_um = Vec3(0, 0, 1);  // the file's box is 1 µm lower
    Scenario s;
    int body = 0, chain = 0;
    const auto contacts = detect_with(s, mesh, Vec3(0, 0, 0.03), &body, &chain);
    const Checked checked = expect_gaps(
        s, contacts, body, chain,
        [&](const oracle::Triangle& t) {
          return min_over(faces,
                          [&](const auto& f) { return oracle::triangle_triangle(t, f).distance; });
        },
        [&](const Vec3& a, const Vec3& b) {
          return min_over(
                     faces,
                     [&](const auto& f) { return oracle::segment_triangle(a, b, f).distance; }) -
                 kRadius;
        },
        1e-6);
    expect_both_checked(checked, format);
  }
}

// A .bullet file written with Bullet's serializer: a static compound (the box and a sphere), a
// static plane far away, and a dynamic body that is no obstacle.
void write_bullet_file(const std::string& path, const Vec3& centre, const Vec3& half,
                       const Vec3& sphere_centre, double sphere_radius) {
  btBoxShape box(btVector3(half.x(), half.y(), half.z()));
  box.setMargin(0.0);
  btSphereShape sphere(sphere_radius);
  btCompoundShape compound;
  btTransform pose = btTransform::getIdentity();
  pose.setOrigin(btVector3(centre.x(), centre.y(), centre.z()));
  compound.addChildShape(pose, &box);
  pose.setOrigin(btVector3(sphere_centre.x(), sphere_centre.y(), sphere_centre.z()));
  compound.addChildShape(pose, &sphere);
  btCollisionObject fixed;
  fixed.setCollisionShape(&compound);
  btStaticPlaneShape far_plane(btVector3(0, 0, 1), -100.0);
  btCollisionObject ground;
  ground.setCollisionShape(&far_plane);
  btSphereShape ball(1.0);
  btRigidBody dynamic(1.0, nullptr, &ball);
  btDefaultSerializer serializer;
  serializer.startSerialization();
  compound.serializeSingleShape(&serializer);
  far_plane.serializeSingleShape(&serializer);
  ball.serializeSingleShape(&serializer);
  fixed.serializeSingleObject(&serializer);
  ground.serializeSingleObject(&serializer);
  dynamic.serializeSingleObject(&serializer);
  serializer.finishSerialization();
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(serializer.getBufferPointer()),
             serializer.getCurrentBufferSize());
}

TEST(Obstacles, StaticObjectsOfABulletFile) {
  const Vec3 centre(0.5, 0.25, -1.75), half(1.5, 1.0, 0.75), ball(0.0, 0.0, 1.875);
  const double ball_radius = 0.75;
  const std::string path = temp_file("obstacles.bullet");
  write_bullet_file(path, centre, half, ball, ball_radius);
  {
    const BulletFile loaded(path);
    EXPECT_EQ(loaded.static_objects().size(), 2u);  // the compound and the far plane
    EXPECT_EQ(loaded.skipped_dynamic_objects(), 1);
  }
  ObstacleSpec file;
  file.shape = ObstacleShape::bullet;
  file.file = path;
  file.offset_um = Vec3(0, 0, -0.03125);
  const Vec3 c = centre + file.offset_um, b = ball + file.offset_um;
  const auto faces = box_faces(c, half);
  Scenario s;
  int body = 0, chain = 0;
  const auto contacts = detect_with(s, file, Vec3::Zero(), &body, &chain);
  const Checked checked = expect_gaps(
      s, contacts, body, chain,
      [&](const oracle::Triangle& t) {
        return std::min(
            min_over(faces,
                     [&](const auto& f) { return oracle::triangle_triangle(t, f).distance; }),
            oracle::point_triangle(b, t).distance - ball_radius);
      },
      [&](const Vec3& p, const Vec3& q) {
        return std::min(min_over(faces,
                                 [&](const auto& f) {
                                   return oracle::segment_triangle(p, q, f).distance;
                                 }),
                        oracle::point_segment(b, p, q).distance - ball_radius) -
               kRadius;
      },
      1e-6);
  expect_both_checked(checked, ".bullet");
}

TEST(Obstacles, UnreadableFilesNameTheFile) {
  const std::string garbage = temp_file("garbage.bullet");
  std::ofstream(garbage) << "not a bullet file";
  ProximityLayer layer({kAlarm, {false, false, false, false, true}});
  ObstacleSpec spec;
  spec.shape = ObstacleShape::bullet;
  spec.file = garbage;
  spec.where.key_path = "obstacle[2].file";
  try {
    layer.add_obstacle(spec);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(garbage), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("obstacle[2].file"), std::string::npos) << e.what();
  }
  spec.shape = ObstacleShape::mesh;
  spec.file = temp_file("missing.obj");
  EXPECT_THROW(layer.add_obstacle(spec), InputError);
  EXPECT_EQ(layer.component_count(), 0);
}

TEST(Obstacles, RefusedWhenTheObstacleClassIsOff) {
  ProximityLayer layer({kAlarm, {true, false, false, false, false}});
  ObstacleSpec plane;
  EXPECT_THROW(layer.add_obstacle(plane), std::invalid_argument);
  EXPECT_THROW(layer.add_walls(Vec3::Zero(), Vec3::Ones()), std::invalid_argument);
}

}  // namespace
}  // namespace filosim
