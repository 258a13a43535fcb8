#include "collision/internal/bullet_checked_file.h"

#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletFileLoader/bDNA.h>
#include <LinearMath/btSerializer.h>

#include <cstdint>
#include <cstring>

#include "collision/internal/bullet_shape_check.h"

namespace filosim {
namespace {

// Checks the objects of one list (collision objects or rigid bodies) as the importer reads them:
// as `Object`, with the name `name_of` gives.
template <typename Object, typename Name>
void check_objects(const btAlignedObjectArray<bParse::bStructHandle*>& objects,
                   const BulletBlocks& blocks, const std::string& kind, const Name& name_of) {
  for (int i = 0; i < objects.size(); ++i) {
    const std::string what = kind + " " + std::to_string(i + 1);
    const auto* object = reinterpret_cast<const Object*>(objects[i]);
    blocks.holds(object, 1, what);
    blocks.check_name(name_of(*object), what);
  }
}

}  // namespace

long CheckedBulletFile::memory_bytes(const bParse::bChunkInd& chunk) const {
  // A struct whose layout in the file is not the memory's (4-byte pointers) is rebuilt in
  // memory struct by struct; otherwise the chunk is copied as it is.
  if (!mFileDNA || mFileDNA->flagEqual(chunk.dna_nr)) return chunk.len;
  const int memory =
      mMemoryDNA->getReverseType(mFileDNA->getType(mFileDNA->getStruct(chunk.dna_nr)[0]));
  if (memory < 0) return chunk.len;
  return long{chunk.nr} * mMemoryDNA->getLength(mMemoryDNA->getStruct(memory)[0]);
}

BulletBlocks CheckedBulletFile::blocks(const SourceLocation& where) {
  // The chunks in the file's order, as the parser met them: each struct chunk has its entry in
  // the parser's table (m_chunks), whose pointer is, after parsing, the address its old pointer
  // resolves to; a name stays in the file's bytes. Where chunks share an old pointer, it resolves
  // to the last one's block (the serializer writes a shape twice when it is a compound's child
  // and a shape of its own); the earlier ones are reachable only from the parser's lists of
  // shapes and objects, which hold every block's own address.
  BulletBlocks blocks(where);
  int next_chunk = 0, next_shape = 0, next_object = 0, next_body = 0;
  const auto set_own = [&](const btAlignedObjectArray<bParse::bStructHandle*>& list, int& next,
                           long bytes) {
    if (next < list.size()) blocks.set(list[next++], {bytes, false});
  };
  const bool wide = mFileBuffer[7] == '-';
  const long header = wide ? 24 : 20;
  for (long at = 12; at + header <= mFileLen;) {
    std::int32_t code, length, struct_number;
    std::memcpy(&code, mFileBuffer + at, 4);
    std::memcpy(&length, mFileBuffer + at + 4, 4);
    std::memcpy(&struct_number, mFileBuffer + at + header - 8, 4);
    // Where the parser stops.
    if (code == BT_MAKE_ID('D', 'N', 'A', '1') || code == BT_MAKE_ID('S', 'D', 'N', 'A') ||
        code == BT_MAKE_ID('E', 'N', 'D', 'B')) {
      break;
    }
    if (struct_number >= 0 && next_chunk < m_chunks.size()) {
      const bParse::bChunkInd& chunk = m_chunks[next_chunk++];
      const long bytes = memory_bytes(chunk);
      blocks.set(chunk.oldPtr, {bytes, false});
      if (code == BT_SHAPE_CODE) set_own(m_collisionShapes, next_shape, bytes);
      if (code == BT_COLLISIONOBJECT_CODE) set_own(m_collisionObjects, next_object, bytes);
      if (code == BT_RIGIDBODY_CODE) set_own(m_rigidBodies, next_body, bytes);
    } else if (struct_number < 0) {
      std::uint64_t old = 0;
      std::memcpy(&old, mFileBuffer + at + 8, wide ? 8 : 4);
      if (void* name = findLibPointer(reinterpret_cast<void*>(old))) {
        blocks.set(name, {length, true});
      }
    }
    at += header + length;
  }
  return blocks;
}

void CheckedBulletFile::check(const SourceLocation& where) {
  const BulletBlocks blocks = this->blocks(where);
  m_constraints.clear();
  m_dynamicsWorldInfo.clear();
  m_bvhs.clear();
  m_triangleInfoMaps.clear();
  if (getFlags() & bParse::FD_DOUBLE_PRECISION) {
    check_objects<btCollisionObjectDoubleData>(m_collisionObjects, blocks, "collision object",
                                               [](const auto& o) { return o.m_name; });
    check_objects<btRigidBodyDoubleData>(m_rigidBodies, blocks, "rigid body", [](const auto& o) {
      return o.m_collisionObjectData.m_name;
    });
  } else {
    check_objects<btCollisionObjectFloatData>(m_collisionObjects, blocks, "collision object",
                                              [](const auto& o) { return o.m_name; });
    check_objects<btRigidBodyFloatData>(m_rigidBodies, blocks, "rigid body", [](const auto& o) {
      return o.m_collisionObjectData.m_name;
    });
  }
  BulletShapeCheck shapes(blocks);
  for (int s = 0; s < m_collisionShapes.size(); ++s) {
    shapes.check(reinterpret_cast<btCollisionShapeData*>(m_collisionShapes[s]),
                 "shape " + std::to_string(s + 1));
  }
}

}  // namespace filosim
