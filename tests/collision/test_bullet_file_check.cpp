// Damaged .bullet files give an InputError instead of crashing Bullet's loader (bParse trusts the
// file's counts and names). The damage is what tools/fuzz bullet found: one changed byte in the
// DNA crashed the loader in bDNA::initCmpFlags; chunks that claim more data than they hold; a
// triangle mesh index past its vertices.
#include <btBulletCollisionCommon.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "collision/bullet_file.h"
#include "common/error.h"

namespace filosim {
namespace {

// One static object of `shape`, as btDefaultSerializer writes it: the shape's chunks, chunk
// "COBJ", then "DNA1".
std::string serialized(btCollisionShape& shape) {
  btCollisionObject object;
  object.setCollisionShape(&shape);
  btDefaultSerializer serializer;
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

std::string write(const std::string& bytes) {
  const auto path = std::filesystem::temp_directory_path() / "filosim-damaged.bullet";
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
  EXPECT_NE(error.find("triangle 1 of a mesh part names vertex 70000 of 6"), std::string::npos)
      << error;
  std::string negative = good;
  const std::int32_t minus = -1;
  std::memcpy(negative.data() + at, &minus, 4);
  EXPECT_NE(load_error(negative).find("names vertex -1"), std::string::npos);
}

TEST(BulletFileCheck, OtherHeadersAreRefused) {
  std::string big_endian = serialized_box();
  big_endian[8] = 'V';
  EXPECT_NE(load_error(big_endian).find("big-endian"), std::string::npos);
  EXPECT_NE(load_error("BULL").find("header"), std::string::npos);
}

}  // namespace
}  // namespace filosim
