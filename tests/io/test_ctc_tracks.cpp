#include <gtest/gtest.h>

#include "io/ctc_tracks.h"
#include "support/ctc_checker.h"

namespace filosim {
namespace {

TEST(TrackBook, CellsPresentThroughoutKeepTheirLabels) {
  TrackBook book(2);
  for (int f = 0; f < 4; ++f) EXPECT_EQ(book.observe(f, {true, true}), (std::vector<int>{1, 2}));
  EXPECT_EQ(book.man_track_text(), "1 0 3 0\n2 0 3 0\n");
}

TEST(TrackBook, ACellThatComesBackGetsANewLabelWithItsParent) {
  TrackBook book(2);
  std::vector<std::vector<int>> labels;
  const std::vector<std::vector<bool>> presence = {{true, true}, {true, false}, {true, false},
                                                   {true, true}, {false, true}, {true, true}};
  for (int f = 0; f < 6; ++f) labels.push_back(book.observe(f, presence[f]));
  EXPECT_EQ(labels[3], (std::vector<int>{1, 3}));
  EXPECT_EQ(labels[5], (std::vector<int>{4, 3}));
  EXPECT_EQ(book.man_track_text(), "1 0 3 0\n2 0 0 0\n3 3 5 2\n4 5 5 1\n");
  // The frames' label sets satisfy the CTC rules.
  std::vector<std::set<int>> frames;
  for (const auto& l : labels) {
    std::set<int> s;
    for (int v : l)
      if (v) s.insert(v);
    frames.push_back(s);
  }
  EXPECT_TRUE(test::ctc_consistent(book.man_track_text(), frames));
}

TEST(TrackBook, ACellAbsentAtFirstStartsLaterUnderItsOwnLabel) {
  TrackBook book(1);
  EXPECT_EQ(book.observe(0, {false}), std::vector<int>{0});
  EXPECT_EQ(book.observe(1, {true}), std::vector<int>{1});
  EXPECT_EQ(book.man_track_text(), "1 1 1 0\n");
}

TEST(CtcChecker, CatchesEveryKindOfInconsistency) {
  const std::vector<std::set<int>> frames = {{1, 2}, {1}, {1, 3}};
  EXPECT_TRUE(test::ctc_consistent("1 0 2 0\n2 0 0 0\n3 2 2 2\n", frames));
  EXPECT_FALSE(test::ctc_consistent("1 0 2 0\n2 0 1 0\n3 2 2 2\n", frames));  // 2 missing in 1
  EXPECT_FALSE(test::ctc_consistent("1 0 2 0\n3 2 2 2\n", frames));           // 2 not listed
  EXPECT_FALSE(test::ctc_consistent("1 0 2 0\n2 0 0 0\n3 2 2 5\n", frames));  // no parent 5
  EXPECT_FALSE(test::ctc_consistent("1 0 2 0\n2 0 0 0\n3 2 2 1\n", frames));  // parent not ended
  EXPECT_FALSE(test::ctc_consistent("1 0 2 0\n2 0 0 0\n3 1 2 2\n", frames));  // 3 absent in 1
}

}  // namespace
}  // namespace filosim
