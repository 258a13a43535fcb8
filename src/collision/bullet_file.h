#pragma once
// The static collision objects of a .bullet file (as Bullet's btDefaultSerializer writes it),
// for `[[obstacle]] shape = "bullet"`: obstacles built with Bullet's own tooling drop into a
// scene. Loaded by Bullet's btBulletWorldImporter without a world; the importer owns the
// objects and shapes and lives as long as this.
#include <memory>
#include <string>
#include <vector>

class btBulletWorldImporter;
class btCollisionObject;

namespace filosim {

class BulletFile {
 public:
  /// Throws InputError naming the file (and key_path) when it cannot be read or holds no
  /// static object. Dynamic bodies in the file (mass > 0) are not obstacles and are skipped.
  explicit BulletFile(const std::string& path, const std::string& key_path = "");
  ~BulletFile() = default;
  BulletFile(const BulletFile&) = delete;
  BulletFile& operator=(const BulletFile&) = delete;

  const std::vector<const btCollisionObject*>& static_objects() const { return objects_; }
  int skipped_dynamic_objects() const { return skipped_; }

 private:
  // The importer frees its objects only when asked to, also when the constructor throws.
  struct ImporterDeleter {
    void operator()(btBulletWorldImporter* importer) const;
  };
  std::unique_ptr<btBulletWorldImporter, ImporterDeleter> importer_;
  std::vector<const btCollisionObject*> objects_;
  int skipped_ = 0;
};

}  // namespace filosim
