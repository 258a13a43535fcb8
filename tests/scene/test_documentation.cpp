// docs/scene-format.md documents exactly the keys the loader accepts: a key the loader knows
// that the reference does not list fails, and so does a documented key the loader rejects.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>

#include "every_key.h"
#include "scene/loader.h"
#include "support/test_paths.h"

namespace filosim {
namespace {

// "## [[cell]]" -> "cell[]", "### [cell.filopodia]" -> "cell[].filopodia", "[[cell.filopodium]]"
// -> "cell[].filopodium[]"; the heading "Top level" -> "".
std::string section_prefix(const std::string& heading) {
  static const std::regex table(R"(^#+\s*(\[\[?)([A-Za-z_.]+)(\]\]?))");
  std::smatch m;
  if (!std::regex_search(heading, m, table)) return "?";
  std::string name = m[2];
  const bool array = m[1] == "[[";
  if (name.rfind("cell.", 0) == 0) name = "cell[]." + name.substr(5);
  return array ? name + "[]" : name;
}

std::set<std::string> documented_keys() {
  std::ifstream in(std::string(::filosim::test::source_dir()) + "/docs/scene-format.md");
  EXPECT_TRUE(in) << "docs/scene-format.md is missing";
  std::set<std::string> keys;
  std::string prefix = "?", line;
  static const std::regex code("`([A-Za-z_][A-Za-z0-9_.\\[\\]]*)`");
  while (std::getline(in, line)) {
    if (line.rfind("#", 0) == 0) {
      prefix = line.find("Top level") != std::string::npos ? "" : section_prefix(line);
      continue;
    }
    if (line.rfind("| `", 0) != 0 || prefix == "?") continue;
    // The first column holds the key(s): "| `body.radii` (or `body.radius`) | ...".
    const std::string first = line.substr(1, line.find('|', 1) - 1);
    for (auto it = std::sregex_iterator(first.begin(), first.end(), code);
         it != std::sregex_iterator(); ++it) {
      const std::string key = (*it)[1];
      keys.insert(prefix.empty() ? key : prefix + "." + key);
    }
  }
  return keys;
}

// Keys that are tables holding other keys (cell[].body) need no row of their own.
std::set<std::string> leaf_keys(const std::set<std::string>& keys) {
  std::set<std::string> leaves;
  for (const auto& k : keys) {
    bool is_table = false;
    for (const auto& other : keys) {
      is_table = is_table || (other.size() > k.size() && other.compare(0, k.size(), k) == 0 &&
                              (other[k.size()] == '.' || other[k.size()] == '['));
    }
    if (!is_table) leaves.insert(k);
  }
  return leaves;
}

TEST(SceneDocumentation, EveryAcceptedKeyIsDocumentedAndViceVersa) {
  const auto dir = test::write_every_key_files();
  const std::set<std::string> known = known_keys_of(test::kEveryKey, dir);
  const std::set<std::string> accepted = leaf_keys(known);
  const std::set<std::string> documented = documented_keys();
  ASSERT_GT(accepted.size(), 80u);
  for (const auto& k : accepted) {
    EXPECT_TRUE(documented.count(k))
        << "the loader accepts `" << k << "` but docs/scene-format.md does not document it";
  }
  for (const auto& k : documented) {
    EXPECT_TRUE(known.count(k)) << "docs/scene-format.md documents `" << k
                                << "` but the loader does not accept it";
  }
}

}  // namespace
}  // namespace filosim
