// Damaged .bullet files give an InputError instead of crashing Bullet's loader (bParse trusts the
// file's counts and names) or its importer (which trusts the parsed structs). The damage is what
// tools/fuzz bullet found: one changed byte in the DNA crashed the loader in bDNA::initCmpFlags;
// chunks that claim more data than they hold; a triangle mesh index past its vertices; a compound
// shape's child pointer that names no chunk. The rest is damage of the same kind: arrays shorter
// than their counts, a shape type whose struct is longer than its chunk, a compound in itself.
#include <btBulletCollisionCommon.h>
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "collision/bullet_file.h"
#include "common/error.h"

namespace filosim {
namespace {

// One static object of `shape`, as btDefaultSerializer writes it: the shape's chunks (with its
// name's where it has one), chunk "COBJ", then "DNA1".
std::string serialized(btCollisionShape& shape, const char* name = nullptr) {
  btCollisionObject object;
  object.setCollisionShape(&shape);
  btDefaultSerializer serializer;
  if (name) serializer.registerNameForPointer(&shape, name);
  serializer.startSerialization();
  shape.serializeSingleShape(&serializer);
  object.serializeSingleObject(&serializer);
  serializer.finishSerialization();
  return std::string(reinterpret_cast<const char*>(serializer.getBufferPointer()),
                     static_cast<std::size_t>(serializer.getCurrentBufferSize()));
}

// A static box: chunk "SHAP", chunk "COBJ", "DNA1".
std::string serialized_box() {
  btBoxShape box(btVector3(1, 2, 3));
  return serialized(box);
}

// One file per test: CTest runs the tests of this file as parallel processes, which wrote and
// read one shared file (a test then read another's bytes).
std::string write(const std::string& bytes) {
  const auto path =
      std::filesystem::temp_directory_path() /
      ("filosim-damaged-" +
       std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".bullet");
  std::ofstream(path, std::ios::binary) << bytes;
  return path.string();
}

// The error when loading `bytes`, or "" when they load.
std::string load_error(const std::string& bytes) {
  try {
    BulletFile file(write(bytes));
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

TEST(BulletFileCheck, TheSerializersOwnFileLoads) {
  const std::string bytes = serialized_box();
  EXPECT_EQ(load_error(bytes), "");
  EXPECT_EQ(BulletFile(write(bytes)).static_objects().size(), 1u);
}

TEST(BulletFileCheck, ADamagedDnaIsRefused) {
  std::string bytes = serialized_box();
  const std::size_t dna = bytes.find("SDNANAME");
  ASSERT_NE(dna, std::string::npos);
  bytes[dna + 40] ^= 0x01;  // a letter of a field name
  EXPECT_NE(load_error(bytes).find("DNA"), std::string::npos) << load_error(bytes);
}

TEST(BulletFileCheck, ChunksThatClaimMoreThanTheyHoldAreRefused) {
  const std::string good = serialized_box();
  // The first chunk's header: code at 12, its length at 16, its struct count at 32.
  std::string longer = good;
  const std::int32_t huge = 1 << 30;
  std::memcpy(longer.data() + 16, &huge, 4);
  EXPECT_NE(load_error(longer).find("past the end"), std::string::npos) << load_error(longer);
  std::string more = good;
  const std::int32_t structs = 1000;
  std::memcpy(more.data() + 32, &structs, 4);
  EXPECT_NE(load_error(more).find("does not hold the structs"), std::string::npos)
      << load_error(more);
  EXPECT_NE(load_error(good.substr(0, good.size() - 100)), "");
  EXPECT_NE(load_error(good.substr(0, 30)), "");
}

// A static triangle mesh (two triangles, 32-bit indices; btTriangleMesh keeps each triangle's
// own three vertices, six in all), serialized.
std::string serialized_mesh() {
  btTriangleMesh mesh(true, false);
  const btVector3 v[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  mesh.addTriangle(v[0], v[1], v[2]);
  mesh.addTriangle(v[0], v[2], v[3]);
  btBvhTriangleMeshShape shape(&mesh, true);
  return serialized(shape);
}

// What tools/fuzz bullet found: an index past the mesh's vertices crashed Bullet while it built
// the mesh's tree. Such a file is an InputError naming the triangle and the vertex.
TEST(BulletFileCheck, AMeshIndexPastItsVerticesIsRefused) {
  const std::string good = serialized_mesh();
  EXPECT_EQ(load_error(good), "");
  EXPECT_EQ(BulletFile(write(good)).static_objects().size(), 1u);
  const std::int32_t sequence[6] = {0, 1, 2, 3, 4, 5};
  const std::string indices(reinterpret_cast<const char*>(sequence), sizeof sequence);
  const std::size_t at = good.find(indices);
  ASSERT_NE(at, std::string::npos) << "no 32-bit index block in the serialized mesh";
  std::string bad = good;
  const std::int32_t past = 70000;
  std::memcpy(bad.data() + at + 5 * 4, &past, 4);  // the second triangle's last vertex
  const std::string error = load_error(bad);
  EXPECT_NE(error.find("triangle 2 of mesh part 1 of shape 1 names vertex 70000 of 6"),
            std::string::npos)
      << error;
  std::string negative = good;
  const std::int32_t minus = -1;
  std::memcpy(negative.data() + at, &minus, 4);
  EXPECT_NE(load_error(negative).find("names vertex -1"), std::string::npos);
}

// The chunks of a serialized file (8-byte pointers) up to its DNA: code, where the data starts,
// its length, and the old pointer by which the other chunks name it.
struct Chunk {
  std::string code;
  std::size_t data, length;
  std::uint64_t old;
};

std::vector<Chunk> chunks(const std::string& bytes) {
  std::vector<Chunk> found;
  for (std::size_t at = 12; at + 24 <= bytes.size();) {
    Chunk chunk{bytes.substr(at, 4), at + 24, 0, 0};
    std::int32_t length;
    std::memcpy(&length, bytes.data() + at + 4, 4);
    std::memcpy(&chunk.old, bytes.data() + at + 8, 8);
    chunk.length = static_cast<std::size_t>(length);
    if (chunk.code == "DNA1") break;
    found.push_back(chunk);
    at = chunk.data + chunk.length;
  }
  return found;
}

template <typename T>
void put(std::string& bytes, std::size_t at, T value) {
  std::memcpy(bytes.data() + at, &value, sizeof value);
}

// Where the data of the serialized mesh's one mesh part (btMeshPartData) starts.
std::size_t mesh_part(const std::string& mesh) {
  for (const Chunk& chunk : chunks(mesh)) {
    if (chunk.code == "ARAY" && chunk.length == sizeof(btMeshPartData)) return chunk.data;
  }
  ADD_FAILURE() << "no mesh part in the serialized mesh";
  return 0;
}

// A static compound of a box and a sphere, named "compound": the compound's chunk "SHAP" (the
// first), its children's array "ARAY", the name, the children's "SHAP"s, "COBJ".
struct Compound {
  std::string bytes;
  Chunk shape, children;
};

Compound serialized_compound() {
  btBoxShape box(btVector3(1, 2, 3));
  btSphereShape sphere(0.5);
  btCompoundShape compound;
  compound.addChildShape(btTransform::getIdentity(), &box);
  compound.addChildShape(btTransform::getIdentity(), &sphere);
  Compound c{serialized(compound, "compound"), {}, {}};
  for (const Chunk& chunk : chunks(c.bytes)) {
    if (chunk.code == "SHAP" && c.shape.code.empty()) c.shape = chunk;
    if (chunk.code == "ARAY" && chunk.length == 2 * sizeof(btCompoundShapeChildData)) {
      c.children = chunk;
    }
  }
  return c;
}

// What tools/fuzz bullet found: a compound's child pointer that bParse could not resolve kept the
// file's raw value, and the importer followed it (a crash in convertCollisionShape).
TEST(BulletFileCheck, ACompoundChildThatNamesNoChunkIsRefused) {
  const Compound good = serialized_compound();
  ASSERT_EQ(good.shape.code, "SHAP");
  ASSERT_EQ(good.children.code, "ARAY");
  ASSERT_NE(good.bytes.find(std::string("compound", 9)), std::string::npos) << "no name chunk";
  EXPECT_EQ(load_error(good.bytes), "");
  const std::size_t child = good.children.data + offsetof(btCompoundShapeChildData, m_childShape);
  std::string bad = good.bytes;
  put(bad, child, std::uint64_t{0x100000000b});
  EXPECT_NE(load_error(bad).find("child 1 of shape 1 points to none of the file's chunks"),
            std::string::npos)
      << load_error(bad);
  // Found next: a child pointer to the compound's name (a block of characters, not aligned).
  int names = 0;
  for (const Chunk& chunk : chunks(good.bytes)) {
    if (good.bytes.compare(chunk.data, 9, std::string("compound", 9)) != 0) continue;
    ++names;
    std::string name = good.bytes;
    put(name, child, chunk.old);
    EXPECT_NE(load_error(name).find("child 1 of shape 1 points to a name, not to structs"),
              std::string::npos)
        << load_error(name);
  }
  EXPECT_EQ(names, 1);
  std::string itself = good.bytes;
  put(itself, child + sizeof(btCompoundShapeChildData), good.shape.old);
  EXPECT_NE(load_error(itself).find("child 2 of shape 1 is a compound shape that holds itself"),
            std::string::npos)
      << load_error(itself);
}

TEST(BulletFileCheck, ArraysShorterThanTheirCountsAreRefused) {
  const Compound compound = serialized_compound();
  std::string more = compound.bytes;
  put(more, compound.shape.data + offsetof(btCompoundShapeData, m_numChildShapes), 3);
  EXPECT_NE(load_error(more).find("shape 1's children needs 3 elements of " +
                                  std::to_string(sizeof(btCompoundShapeChildData)) + " bytes"),
            std::string::npos)
      << load_error(more);
  std::string negative = compound.bytes;
  put(negative, compound.shape.data + offsetof(btCompoundShapeData, m_numChildShapes), -1);
  EXPECT_NE(load_error(negative).find("has -1 children"), std::string::npos);

  const std::string mesh = serialized_mesh();
  std::string bad = mesh;
  put(bad, mesh_part(mesh) + offsetof(btMeshPartData, m_numVertices), 1000);
  EXPECT_NE(load_error(bad).find("mesh part 1 of shape 1's vertices needs 1000 elements"),
            std::string::npos)
      << load_error(bad);
}

// Bullet builds the tree of a mesh without triangles past the end of its empty node array (a
// crash in btQuantizedBvh::buildTree once the file's own tree is no longer used).
TEST(BulletFileCheck, AMeshPartWithoutTrianglesIsRefused) {
  const std::string mesh = serialized_mesh();
  std::string empty = mesh;
  put(empty, mesh_part(mesh) + offsetof(btMeshPartData, m_numTriangles), 0);
  EXPECT_NE(load_error(empty).find("mesh part 1 of shape 1 has no triangles"), std::string::npos)
      << load_error(empty);
}

// The importer casts a shape's struct by the type the file names.
TEST(BulletFileCheck, AShapeTypeWhoseStructIsLongerThanItsChunkIsRefused) {
  std::string bytes = serialized_box();
  const Chunk box = chunks(bytes).at(0);
  put(bytes, box.data + offsetof(btCollisionShapeData, m_shapeType),
      int{CONVEX_HULL_SHAPE_PROXYTYPE});
  EXPECT_NE(load_error(bytes).find("shape 1 (a convex hull) needs " +
                                   std::to_string(sizeof(btConvexHullShapeData)) +
                                   " bytes; its chunk holds " + std::to_string(box.length)),
            std::string::npos)
      << load_error(bytes);
}

TEST(BulletFileCheck, OtherHeadersAreRefused) {
  std::string big_endian = serialized_box();
  big_endian[8] = 'V';
  EXPECT_NE(load_error(big_endian).find("big-endian"), std::string::npos);
  EXPECT_NE(load_error("BULL").find("header"), std::string::npos);
}

}  // namespace
}  // namespace filosim
