#include "collision/bullet_file.h"

#include <btBulletCollisionCommon.h>
#include <btBulletWorldImporter.h>

#include <fstream>
#include <iterator>

#include "collision/internal/bullet_file_check.h"
#include "common/error.h"

namespace filosim {

BulletFile::BulletFile(const std::string& path, const std::string& key_path)
    : importer_(new btBulletWorldImporter(nullptr)) {
  const SourceLocation where{path, 0, 0, key_path};
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(where, "cannot open the .bullet file");
  check_bullet_file_layout(
      std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()), where);
  if (!importer_->loadFile(path.c_str())) {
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
