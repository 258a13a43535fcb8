#include "pipeline/output_folder.h"

#include <gtest/gtest.h>

#include <fstream>

#include "common/error.h"

namespace filosim {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const char* name) {
  const fs::path p = fs::temp_directory_path() / "filosim-output-folder" / name;
  fs::remove_all(p);
  return p;
}

// What `folder` holds, by name.
std::vector<std::string> entries(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(folder)) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

// The message of the InputError that check_output_folder throws ("" if none).
std::string refusal(const fs::path& p, bool force) {
  try {
    check_output_folder(p, force);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A folder as a killed run leaves it: the marker, frames, hidden temporaries, no run.json.
fs::path killed_run(const char* name) {
  const fs::path p = fresh(name);
  mark_output_folder(p);
  fs::create_directories(p / "01");
  std::ofstream(p / "01" / "t000.tif") << "x";
  std::ofstream(p / ".steps.csv.tmp1-0") << "";
  return p;
}

TEST(OutputFolder, CreatesAMissingFolderWithTheMarkerOnly) {
  const fs::path p = fresh("new") / "nested";
  prepare_output_folder(p, false);
  EXPECT_EQ(entries(p), std::vector<std::string>{kOutputFolderMarker});
}

TEST(OutputFolder, ReplacesAnEarlierRun) {
  const fs::path p = fresh("earlier");
  fs::create_directories(p / "01");
  std::ofstream(p / "run.json") << "{}";
  std::ofstream(p / "01" / "t000.tif") << "x";
  prepare_output_folder(p, false);
  EXPECT_EQ(entries(p), std::vector<std::string>{kOutputFolderMarker});
}

TEST(OutputFolder, RefusesAKilledRunWithoutForceAndSaysSo) {
  const fs::path p = killed_run("killed");
  EXPECT_NE(refusal(p, false).find("--force"), std::string::npos) << refusal(p, false);
  EXPECT_THROW(prepare_output_folder(p, false), InputError);
  EXPECT_TRUE(fs::exists(p / "01" / "t000.tif"));
}

TEST(OutputFolder, ForceReplacesAKilledRun) {
  const fs::path p = killed_run("forced");
  EXPECT_EQ(refusal(p, true), "");
  prepare_output_folder(p, true);
  EXPECT_EQ(entries(p), std::vector<std::string>{kOutputFolderMarker});
}

TEST(OutputFolder, RefusesAFolderOfOtherFilesEvenWithForce) {
  const fs::path p = fresh("foreign");
  fs::create_directories(p);
  std::ofstream(p / "thesis.tex") << "precious";
  for (const bool force : {false, true}) {
    EXPECT_NE(refusal(p, force).find("not written by filosim"), std::string::npos)
        << refusal(p, force);
    EXPECT_THROW(prepare_output_folder(p, force), InputError);
    EXPECT_EQ(entries(p), std::vector<std::string>{"thesis.tex"});
  }
}

// A comparison's folder is recognised by its own report, compare.json.
TEST(OutputFolder, TheReportNamesAFinishedOutput) {
  const fs::path p = fresh("compare");
  fs::create_directories(p);
  std::ofstream(p / "compare.json") << "{}";
  EXPECT_NO_THROW(check_output_folder(p, false, "compare.json"));
  EXPECT_THROW(check_output_folder(p, false, "run.json"), InputError);
}

}  // namespace
}  // namespace filosim
