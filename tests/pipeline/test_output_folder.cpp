#include <gtest/gtest.h>

#include <fstream>

#include "common/error.h"
#include "pipeline/output_folder.h"

namespace filosim {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const char* name) {
  const fs::path p = fs::temp_directory_path() / "filosim-output-folder" / name;
  fs::remove_all(p);
  return p;
}

TEST(OutputFolder, CreatesAMissingFolder) {
  const fs::path p = fresh("new") / "nested";
  prepare_output_folder(p);
  EXPECT_TRUE(fs::is_directory(p));
}

TEST(OutputFolder, ReplacesAnEarlierRun) {
  const fs::path p = fresh("earlier");
  fs::create_directories(p / "01");
  std::ofstream(p / "run.json") << "{}";
  std::ofstream(p / "01" / "t000.tif") << "x";
  prepare_output_folder(p);
  EXPECT_TRUE(fs::is_empty(p));
}

TEST(OutputFolder, RefusesAFolderOfOtherFiles) {
  const fs::path p = fresh("foreign");
  fs::create_directories(p);
  std::ofstream(p / "thesis.tex") << "precious";
  EXPECT_THROW(prepare_output_folder(p), InputError);
  EXPECT_TRUE(fs::exists(p / "thesis.tex"));
}

}  // namespace
}  // namespace filosim
