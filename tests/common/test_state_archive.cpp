// common/state_archive.h: what StateWriter stores, StateReader gives back bit for bit, through
// one persist function for both directions; a short or damaged byte string is an error.
#include "common/state_archive.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/types.h"

namespace filosim {
namespace {

struct Plain {
  int a = 0;
  double b = 0.0;
};

// A class that lists its members once, as the run's classes do.
class Saved {
 public:
  template <class Archive>
  void persist_run_state(Archive& archive) {
    archive(x_)(q_)(names_)(by_key_)(maybe_)(plain_)(flag_);
    if constexpr (Archive::reads) restored_ = true;
  }

  Mat3X x_;
  Quat q_ = Quat::Identity();
  std::vector<std::string> names_;
  std::map<int, std::vector<double>> by_key_;
  std::optional<double> maybe_;
  std::vector<Plain> plain_;
  bool flag_ = false;
  bool restored_ = false;
};

std::uint64_t bits(double d) {
  std::uint64_t u;
  std::memcpy(&u, &d, sizeof u);
  return u;
}

TEST(StateArchive, GivesBackEveryValueBitForBit) {
  Saved saved;
  saved.x_ = Mat3X::Random(3, 5);
  saved.x_(0, 0) = -0.0;
  saved.x_(1, 0) = std::numeric_limits<double>::quiet_NaN();
  saved.x_(2, 0) = std::numeric_limits<double>::denorm_min();
  saved.q_ = Quat(0.1, 0.2, 0.3, 0.4);  // not normalised: stored as is
  saved.names_ = {"", "two\nlines", std::string("nul\0byte", 8)};
  saved.by_key_ = {{3, {1.0 / 3.0}}, {-1, {}}};
  saved.maybe_ = 0.1;
  saved.plain_ = {{1, 2.5}, {-7, 1e300}};
  saved.flag_ = true;
  StateWriter out;
  out(saved);

  Saved restored;
  restored.maybe_.reset();
  StateReader in(out.bytes());
  in(restored);
  EXPECT_TRUE(in.at_end());
  EXPECT_TRUE(restored.restored_);
  ASSERT_EQ(restored.x_.cols(), 5);
  for (Eigen::Index i = 0; i < saved.x_.size(); ++i) {
    EXPECT_EQ(bits(restored.x_.data()[i]), bits(saved.x_.data()[i])) << i;
  }
  EXPECT_EQ(restored.q_.coeffs(), saved.q_.coeffs());
  EXPECT_EQ(restored.names_, saved.names_);
  EXPECT_EQ(restored.by_key_, saved.by_key_);
  ASSERT_TRUE(restored.maybe_);
  EXPECT_EQ(*restored.maybe_, 0.1);
  ASSERT_EQ(restored.plain_.size(), 2u);
  EXPECT_EQ(restored.plain_[1].a, -7);
  EXPECT_EQ(restored.plain_[1].b, 1e300);
  EXPECT_TRUE(restored.flag_);
  EXPECT_FALSE(saved.restored_) << "writing changed what was written";
}

TEST(StateArchive, RefusesBytesThatEndEarlyOrCountTooMuch) {
  std::vector<double> v(10, 1.0);
  StateWriter out;
  out(v);
  const std::string& bytes = out.bytes();
  std::vector<double> back;
  StateReader shorter(std::string_view(bytes).substr(0, bytes.size() - 1));
  EXPECT_THROW(shorter(back), std::runtime_error);

  // A count larger than the bytes left is refused before anything is allocated for it.
  StateWriter huge;
  huge(std::uint64_t{1} << 60);
  StateReader damaged(huge.bytes());
  EXPECT_THROW(damaged(back), std::runtime_error);
}

}  // namespace
}  // namespace filosim
