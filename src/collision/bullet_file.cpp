#include "collision/bullet_file.h"

#include <btBulletCollisionCommon.h>
#include <btBulletWorldImporter.h>

#include <fstream>
#include <iterator>

#include "collision/internal/bullet_checked_file.h"
#include "collision/internal/bullet_file_check.h"
#include "common/error.h"

namespace filosim {

BulletFile::BulletFile(const std::string& path, const std::string& key_path)
    : importer_(new btBulletWorldImporter(nullptr)) {
  const SourceLocation where{path, 0, 0, key_path};
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(where, "cannot open the .bullet file");
  std::string bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>{});
  check_bullet_file_layout(bytes, where);
  // Parsed here rather than by the importer's loadFile, so that what the importer follows is
  // checked between parsing and building shapes from it (bullet_checked_file.h).
  CheckedBulletFile file(bytes.data(), static_cast<int>(bytes.size()));
  if (!(file.getFlags() & bParse::FD_OK)) {
    throw InputError(where, "not a .bullet file Bullet's world importer can read");
  }
  file.parse(0);
  file.check(where);
  if (!importer_->convertAllObjects(&file)) {
    throw InputError(where, "not a .bullet file Bullet's world importer can read");
  }
  for (int i = 0; i < importer_->getNumRigidBodies(); ++i) {
    const btCollisionObject* object = importer_->getRigidBodyByIndex(i);
    if (object->isStaticObject()) {
      objects_.push_back(object);
    } else {
      ++skipped_;
    }
  }
  if (objects_.empty()) {
    throw InputError(where, "the .bullet file holds no static collision object (" +
                                std::to_string(skipped_) + " dynamic ones)");
  }
}

void BulletFile::ImporterDeleter::operator()(btBulletWorldImporter* importer) const {
  importer->deleteAllData();
  delete importer;
}

}  // namespace filosim
