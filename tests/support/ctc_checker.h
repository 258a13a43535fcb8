#pragma once
// The Cell Tracking Challenge's consistency rules for a tracking annotation (as its own
// checker applies them): every label listed in man_track.txt is present in each frame of its
// range [B, E] and in no other frame; no unlisted label appears; a parent is 0 or a listed
// label whose track ends before the child's begins.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

namespace filosim::test {

/// `frames[f]` = the set of non-zero labels present in frame f's mask.
::testing::AssertionResult ctc_consistent(const std::string& man_track_text,
                                          const std::vector<std::set<int>>& frames);

}  // namespace filosim::test
