// Cuts of the paper scenes (scenes/paper/*.toml): a few frames around the first contacts of
// every kind (scene_cut.h: starting from the cells' trajectory positions just before them), run
// through the CLI as a user would; then, from the output folder
// alone, the contacts.csv rows of each kind, the independent interpenetration audit of the
// exported meshes (issue 7: no penetration deeper than 0.02 µm) and the Cell Tracking
// Challenge consistency of the tracks (issue 10).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "scene_cut.h"
#include "support/ctc_checker.h"
#include "support/run_outputs.h"
#include "support/test_paths.h"

namespace filosim::test {
namespace {

namespace fs = std::filesystem;

constexpr double kMaxPenetrationUm = 0.02;  // issue 7
// A pair pressed together at the end of a frame keeps solver.contact_distance (0.01 µm); the
// audit sees its surfaces that close.
constexpr double kTouchUm = 0.05;

struct PaperCut {
  const char* scene;  ///< file stem in scenes/paper/
  CutSpec cut;        ///< which frames
  /// The contacts.csv classes the cut must show (the scene's comments say in which frames).
  std::vector<std::string> classes;
};

void PrintTo(const PaperCut& c, std::ostream* os) {
  *os << c.scene << " frames " << c.cut.first_frame << "+" << c.cut.frames;
}

class PaperSceneCut : public ::testing::TestWithParam<PaperCut> {};

TEST_P(PaperSceneCut, RunsWithEveryContactKindNoPenetrationAndConsistentTracks) {
  const PaperCut& c = GetParam();
  const fs::path work = fs::path(::filosim::test::binary_dir()) / "tests" / "scenes" / c.scene;
  const fs::path out = work / "out";
  const fs::path cut = write_scene_cut(fs::path(::filosim::test::source_dir()) / "scenes" /
                                           "paper" / (std::string(c.scene) + ".toml"),
                                       work, c.cut);
  const std::string command = std::string("\"") + ::filosim::test::executable() + "\" run \"" +
                              cut.string() + "\" -o \"" + out.string() + "\" --quiet";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;

  const auto contacts = read_contacts_csv(out / "contacts.csv");
  for (const std::string& k : c.classes) {
    const auto frames = frames_in_contact(contacts, k);
    std::cout << c.scene << ": " << k << " contacts in frames " << frame_ranges(frames) << '\n';
    EXPECT_FALSE(frames.empty()) << k << ": no contact in the cut";
  }

  const auto audit = audit_run(out);
  ASSERT_EQ(static_cast<int>(audit.size()), c.cut.frames);
  for (const std::string& k : c.classes) {
    // The contacts the solver reports are seen by the audit as surfaces that close.
    EXPECT_FALSE(frames_touching(audit, k, kTouchUm).empty()) << k;
  }
  const Deepest d = deepest_penetration(audit);
  std::cout << c.scene << ": smallest surface distance " << d.distance_um << " um (frame "
            << d.frame << ", " << d.a << " / " << d.b << ")\n";
  EXPECT_GE(d.distance_um, -kMaxPenetrationUm)
      << "frame " << d.frame << ", " << d.a << " / " << d.b;

  EXPECT_TRUE(ctc_consistent(read_text(out / "01_GT" / "TRA" / "man_track.txt"),
                             track_labels(out, c.cut.frames)));
}

INSTANTIATE_TEST_SUITE_P(
    Paper, PaperSceneCut,
    ::testing::Values(PaperCut{"two_cells",
                               {35, 8, 2},
                               {"body-body", "body-filopodium", "filopodium-filopodium"}},
                      PaperCut{"three_cells",
                               {26, 10, 2},
                               {"body-body", "body-filopodium", "filopodium-filopodium"}}),
    [](const ::testing::TestParamInfo<PaperCut>& i) { return std::string(i.param.scene); });

}  // namespace
}  // namespace filosim::test
