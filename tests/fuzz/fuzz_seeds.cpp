// Writes the generated part of the fuzz targets' seed corpora (tools/fuzz adds the scenes/ files):
// valid inputs of every encoding each reader knows, made with the project's own writers where it
// has them, so that the fuzzers start from deep inside each format. Usage: fuzz_seeds DIR
// (writes DIR/<target>/...).
#include <BulletCollision/Gimpact/btGImpactShape.h>
#include <btBulletDynamicsCommon.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

#include "every_key.h"
#include "io/tiff.h"
#include "io/vtk_xml.h"
#include "random_scene.h"

namespace fs = std::filesystem;
using namespace filosim;

namespace {

void write(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << bytes;
}

// A unit cube as six positively oriented tetrahedra around its diagonal (corner c = x + 2y + 4z).
struct Cube {
  Mat3X points = Mat3X(3, 8);
  Mat4Xi tets = Mat4Xi(4, 6);
  Cube() {
    for (int c = 0; c < 8; ++c) points.col(c) = Vec3(c & 1, (c >> 1) & 1, (c >> 2) & 1);
    const std::array<std::array<int, 3>, 6> orders = {
        {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
    for (int t = 0; t < 6; ++t) {
      const int a = 1 << orders[t][0], b = a | (1 << orders[t][1]);
      tets.col(t) = Eigen::Vector4i(0, a, b, 7);
      const Vec3 p0 = points.col(0);
      const double volume = (points.col(a) - p0).cross(points.col(b) - p0).dot(points.col(7) - p0);
      if (volume < 0) std::swap(tets(1, t), tets(2, t));
    }
  }
};

std::string gmsh(const Cube& cube) {
  std::ostringstream s;
  s << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 8 1 8\n3 1 0 8\n";
  for (int i = 1; i <= 8; ++i) s << i << "\n";
  for (int i = 0; i < 8; ++i) {
    s << cube.points(0, i) << " " << cube.points(1, i) << " " << cube.points(2, i) << "\n";
  }
  s << "$EndNodes\n$Elements\n2 7 1 7\n2 1 2 1\n1 1 2 3\n3 1 4 6\n";
  for (int t = 0; t < 6; ++t) {
    s << 2 + t;
    for (int i = 0; i < 4; ++i) s << " " << 1 + cube.tets(i, t);
    s << "\n";
  }
  s << "$EndElements\n";
  return s.str();
}

// The cube's 12 boundary triangles, outward counter-clockwise.
std::vector<std::array<int, 3>> cube_faces() {
  return {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
          {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
}

std::string obj(const Cube& cube) {
  std::ostringstream s;
  s << "# cube\no cube\n";
  for (int i = 0; i < 8; ++i) {
    s << "v " << cube.points(0, i) << " " << cube.points(1, i) << " " << cube.points(2, i) << "\n";
  }
  s << "vn 0 0 1\nvt 0 0\n";
  for (const auto& f : cube_faces()) {
    s << "f " << f[0] + 1 << "/1/1 " << f[1] + 1 << "//1 " << f[2] + 1 << "\n";
  }
  s << "f -1 -2 -3 -4\n";  // a relative quad, split into a fan
  return s.str();
}

std::string ascii_stl(const Cube& cube) {
  std::ostringstream s;
  s << "solid cube\n";
  for (const auto& f : cube_faces()) {
    s << " facet normal 0 0 0\n  outer loop\n";
    for (int v : f) {
      s << "   vertex " << cube.points(0, v) << " " << cube.points(1, v) << " " << cube.points(2, v)
        << "\n";
    }
    s << "  endloop\n endfacet\n";
  }
  s << "endsolid cube\n";
  return s.str();
}

std::string binary_stl(const Cube& cube) {
  std::string s(80, ' ');
  const auto faces = cube_faces();
  const auto put = [&s](const void* p, std::size_t n) { s.append(static_cast<const char*>(p), n); };
  const std::uint32_t count = static_cast<std::uint32_t>(faces.size());
  put(&count, 4);
  for (const auto& f : faces) {
    const float zero[3] = {0, 0, 0};
    put(zero, 12);
    for (int v : f) {
      const float p[3] = {float(cube.points(0, v)), float(cube.points(1, v)),
                          float(cube.points(2, v))};
      put(p, 12);
    }
    const std::uint16_t attribute = 0;
    put(&attribute, 2);
  }
  return s;
}

// The cube's twelve faces as triangles of a Bullet mesh.
void add_cube_triangles(const Cube& cube, btTriangleMesh& triangles) {
  for (const auto& f : cube_faces()) {
    btVector3 v[3];
    for (int i = 0; i < 3; ++i) {
      v[i] = btVector3(cube.points(0, f[i]), cube.points(1, f[i]), cube.points(2, f[i]));
    }
    triangles.addTriangle(v[0], v[1], v[2]);
  }
}

// Static objects of several shapes (box, sphere, plane, a compound, a triangle mesh) and a dynamic
// body, through Bullet's serializer as in tests/collision/test_obstacles.cpp.
std::string bullet(const Cube& cube) {
  btBoxShape box(btVector3(1, 2, 3));
  btSphereShape sphere(0.5);
  btCompoundShape compound;
  btTransform pose = btTransform::getIdentity();
  pose.setOrigin(btVector3(1, 0, 0));
  compound.addChildShape(pose, &box);
  compound.addChildShape(btTransform::getIdentity(), &sphere);
  btStaticPlaneShape plane(btVector3(0, 0, 1), -10.0);
  btTriangleMesh triangles;
  add_cube_triangles(cube, triangles);
  btBvhTriangleMeshShape mesh(&triangles, true);
  btCollisionObject fixed, ground, surface;
  fixed.setCollisionShape(&compound);
  ground.setCollisionShape(&plane);
  surface.setCollisionShape(&mesh);
  btRigidBody dynamic(1.0, nullptr, &sphere);
  btDefaultSerializer serializer;
  serializer.startSerialization();
  for (btCollisionShape* s :
       std::initializer_list<btCollisionShape*>{&compound, &plane, &mesh, &sphere}) {
    s->serializeSingleShape(&serializer);
  }
  for (btCollisionObject* o :
       {&fixed, &ground, &surface, static_cast<btCollisionObject*>(&dynamic)}) {
    o->serializeSingleObject(&serializer);
  }
  serializer.finishSerialization();
  return std::string(reinterpret_cast<const char*>(serializer.getBufferPointer()),
                     static_cast<std::size_t>(serializer.getCurrentBufferSize()));
}

// The other shapes the importer converts, each a static object with a name: convex hull,
// multi-sphere, capsule, cylinder, cone, a scaled triangle mesh (16-bit indices) and a GImpact
// mesh, so that the fuzzer starts from every struct the .bullet check reads.
std::string bullet_shapes(const Cube& cube) {
  btConvexHullShape hull;
  for (int v = 0; v < cube.points.cols(); ++v) {
    hull.addPoint(btVector3(cube.points(0, v), cube.points(1, v), cube.points(2, v)));
  }
  const btVector3 centres[2] = {{0, 0, 0}, {1, 0, 0}};
  const btScalar radii[2] = {0.5, 0.25};
  btMultiSphereShape spheres(centres, radii, 2);
  btCapsuleShapeX capsule(0.5, 2.0);
  btCylinderShapeZ cylinder(btVector3(1, 1, 2));
  btConeShape cone(0.5, 1.0);
  btTriangleMesh triangles(false, false);
  add_cube_triangles(cube, triangles);
  btBvhTriangleMeshShape mesh(&triangles, true);
  btScaledBvhTriangleMeshShape scaled(&mesh, btVector3(2, 2, 2));
  btGImpactMeshShape gimpact(&triangles);
  btCollisionShape* shapes[] = {&hull, &spheres, &capsule, &cylinder, &cone, &scaled, &gimpact};
  btCollisionObject objects[std::size(shapes)];
  btDefaultSerializer serializer;
  serializer.startSerialization();
  for (std::size_t i = 0; i < std::size(shapes); ++i) {
    objects[i].setCollisionShape(shapes[i]);
    serializer.registerNameForPointer(&objects[i], i % 2 ? "odd" : "even");
    shapes[i]->serializeSingleShape(&serializer);
    objects[i].serializeSingleObject(&serializer);
  }
  serializer.finishSerialization();
  return std::string(reinterpret_cast<const char*>(serializer.getBufferPointer()),
                     static_cast<std::size_t>(serializer.getCurrentBufferSize()));
}

// A small Gaussian bead, as 8-bit, 16-bit and float stacks.
void psf_seeds(const fs::path& dir) {
  const Vec3i dims(9, 7, 5);
  std::vector<float> bead;
  for (int k = 0; k < dims.z(); ++k) {
    for (int j = 0; j < dims.y(); ++j) {
      for (int i = 0; i < dims.x(); ++i) {
        bead.push_back(float(
            std::exp(-0.3 * ((i - 4) * (i - 4) + (j - 3) * (j - 3) + 2 * (k - 2) * (k - 2)))));
      }
    }
  }
  const TiffStackInfo info{dims, Vec3(0.1, 0.1, 0.25), 2.0};
  fs::create_directories(dir);
  write_tiff_stack(dir / "float.tif", std::span<const float>(bead), info);
  std::vector<std::uint8_t> bytes;
  std::vector<std::uint16_t> words;
  for (float v : bead) {
    bytes.push_back(std::uint8_t(255 * v));
    words.push_back(std::uint16_t(65535 * v));
  }
  write_tiff_stack(dir / "uint8.tif", std::span<const std::uint8_t>(bytes), info);
  write_tiff_stack(dir / "uint16.tif", std::span<const std::uint16_t>(words), info);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_seeds DIR\n";
    return 2;
  }
  const fs::path dir = argv[1];
  const Cube cube;
  write(dir / "scene/every_key.toml", test::kEveryKey);
  for (int seed = 0; seed < 20; ++seed) {
    write(dir / ("scene/random_" + std::to_string(seed) + ".toml"), test::random_scene_text(seed));
  }
  fs::create_directories(dir / "vtu");
  write_vtu_tetrahedra(dir / "vtu/ascii.vtu", cube.points, cube.tets, {}, {}, VtkEncoding::ascii);
  write_vtu_tetrahedra(dir / "vtu/base64.vtu", cube.points, cube.tets,
                       {{"label", MatX::Ones(1, 8), true}}, {{"stress", MatX::Zero(6, 6), false}},
                       VtkEncoding::base64);
  write(dir / "msh/cube.msh", gmsh(cube));
  write(dir / "obj/cube.obj", obj(cube));
  write(dir / "stl/ascii.stl", ascii_stl(cube));
  write(dir / "stl/binary.stl", binary_stl(cube));
  write(dir / "bullet/objects.bullet", bullet(cube));
  write(dir / "bullet/shapes.bullet", bullet_shapes(cube));
  psf_seeds(dir / "psf");
  return 0;
}
