#include "support/file_contents.h"

#include <fstream>
#include <sstream>

namespace filosim::test {

std::string file_contents(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace filosim::test
