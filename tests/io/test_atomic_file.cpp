#include <gtest/gtest.h>

#include <fstream>

#include "io/atomic_file.h"
#include "io/sha256.h"

namespace filosim {
namespace {

namespace fs = std::filesystem;

TEST(AtomicFile, NothingUnderTheFinalNameUntilCommitted) {
  const fs::path dir = fs::temp_directory_path() / "filosim-atomic";
  fs::remove_all(dir);
  const fs::path target = dir / "sub" / "file.txt";
  {
    AtomicFile f(target);
    std::ofstream(f.temp_path()) << "partial";
    EXPECT_FALSE(fs::exists(target));
    EXPECT_EQ(f.temp_path().parent_path(), target.parent_path());
  }  // not committed: the temporary is removed
  EXPECT_FALSE(fs::exists(target));
  EXPECT_TRUE(fs::is_empty(target.parent_path()));
  write_file_atomically(target, [](std::ostream& o) { o << "complete"; });
  std::ifstream in(target);
  std::string s;
  in >> s;
  EXPECT_EQ(s, "complete");
  EXPECT_TRUE(fs::is_empty(target.parent_path()) == false);
  EXPECT_EQ(std::distance(fs::directory_iterator(target.parent_path()), fs::directory_iterator{}),
            1);
}

TEST(Sha256, KnownDigest) {
  EXPECT_EQ(sha256_of("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

}  // namespace
}  // namespace filosim
