#include <gtest/gtest.h>

#include "common/error.h"

namespace filosim {
namespace {

TEST(InputError, NamesFileLineColumnAndKey) {
  const InputError e({"scene.toml", 12, 5, "cell[1].body.radius"}, "expected a length");
  EXPECT_STREQ(e.what(), "scene.toml:12:5: cell[1].body.radius: expected a length");
}

TEST(DiagnosticList, CollectsAllErrorsBeforeThrowing) {
  DiagnosticList list;
  list.error({"a.toml", 1, 1, "x"}, "first");
  list.warning({"a.toml", 2, 1, "y"}, "just a warning");
  list.error({"a.toml", 3, 7, "z"}, "second");
  try {
    list.throw_if_errors();
    FAIL() << "no exception";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 2u);
    EXPECT_EQ(e.diagnostics()[1].where.line, 3);
    EXPECT_NE(std::string(e.what()).find("a.toml:3:7: z: second"), std::string::npos);
  }
}

}  // namespace
}  // namespace filosim
