#include "support/test_paths.h"

namespace filosim::test {

const std::string& source_dir() {
  static const std::string path = FILOSIM_SOURCE_DIR;
  return path;
}

const std::string& binary_dir() {
  static const std::string path = FILOSIM_BINARY_DIR;
  return path;
}

const std::string& executable() {
  static const std::string path = FILOSIM_EXECUTABLE;
  return path;
}

}  // namespace filosim::test
