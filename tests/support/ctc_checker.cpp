#include "support/ctc_checker.h"

#include <map>
#include <sstream>

namespace filosim::test {

::testing::AssertionResult ctc_consistent(const std::string& text,
                                          const std::vector<std::set<int>>& frames) {
  struct Track {
    int b, e, p;
  };
  std::map<int, Track> tracks;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::istringstream fields(line);
    int l, b, e, p;
    if (!(fields >> l >> b >> e >> p) || l <= 0 || b > e) {
      return ::testing::AssertionFailure() << "malformed line '" << line << "'";
    }
    if (!tracks.emplace(l, Track{b, e, p}).second) {
      return ::testing::AssertionFailure() << "label " << l << " listed twice";
    }
  }
  for (const auto& [l, t] : tracks) {
    if (t.p != 0) {
      const auto parent = tracks.find(t.p);
      if (parent == tracks.end()) {
        return ::testing::AssertionFailure()
               << "label " << l << ": parent " << t.p << " is not listed";
      }
      if (parent->second.e >= t.b) {
        return ::testing::AssertionFailure()
               << "label " << l << ": parent " << t.p << " does not end before frame " << t.b;
      }
    }
    for (int f = 0; f < static_cast<int>(frames.size()); ++f) {
      const bool in_range = f >= t.b && f <= t.e;
      const bool present = frames[static_cast<std::size_t>(f)].count(l) > 0;
      if (in_range != present) {
        return ::testing::AssertionFailure()
               << "label " << l << " is " << (present ? "present" : "absent") << " in frame " << f
               << (in_range ? ", inside" : ", outside") << " its range [" << t.b << ", " << t.e
               << "]";
      }
    }
  }
  for (int f = 0; f < static_cast<int>(frames.size()); ++f) {
    for (int l : frames[static_cast<std::size_t>(f)]) {
      if (!tracks.count(l)) {
        return ::testing::AssertionFailure()
               << "label " << l << " in frame " << f << " is not listed";
      }
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace filosim::test
