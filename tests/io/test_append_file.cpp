#include "io/append_file.h"
#include "support/file_contents.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace filosim {
namespace {

namespace fs = std::filesystem;
using test::file_contents;

fs::path fresh_file(const char* name) {
  const fs::path dir = fs::temp_directory_path() / "filosim-append" / name;
  fs::remove_all(dir);
  return dir / "sub" / "log.csv";
}

// A reader sees every block as soon as it is appended, under the final name.
TEST(AppendFile, EachBlockIsReadableAtOnce) {
  const fs::path path = fresh_file("blocks");
  AppendFile f(path);
  EXPECT_EQ(file_contents(path), "");
  f.append("a,b\n");
  EXPECT_EQ(file_contents(path), "a,b\n");
  f.append("1,2\n3,4\n");
  EXPECT_EQ(file_contents(path), "a,b\n1,2\n3,4\n");
  f.close();
  f.close();  // a second close does nothing
  EXPECT_EQ(file_contents(path), "a,b\n1,2\n3,4\n");
}

TEST(AppendFile, ReplacesAnEarlierFile) {
  const fs::path path = fresh_file("earlier");
  fs::create_directories(path.parent_path());
  std::ofstream(path) << "old contents";
  AppendFile f(path);
  f.append("new\n");
  EXPECT_EQ(file_contents(path), "new\n");
}

// A full disk, simulated by a file-size limit: the block that does not fit is not left half
// written, the error names the file, and the blocks before it are intact.
TEST(AppendFile, ABlockThatDoesNotFitIsTakenBack) {
  const fs::path path = fresh_file("full");
  AppendFile f(path);
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);  // write() fails with EFBIG instead
  rlimit small = old;
  small.rlim_cur = 100;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message;
  f.append(std::string(59, 'a') + "\n");
  try {
    f.append(std::string(59, 'b') + "\n");
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_EQ(file_contents(path), std::string(59, 'a') + "\n");
  // The file goes on from its last complete block once there is room again.
  f.append("c\n");
  EXPECT_EQ(file_contents(path), std::string(59, 'a') + "\nc\n");
}

}  // namespace
}  // namespace filosim
