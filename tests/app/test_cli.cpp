// The command line without a run: help, version, exit codes of bad input. None of these builds
// geometry, so they are quick; none of them may write into OUT.
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>

#include "common/version.h"
#include "pipeline/small_scene.h"
#include "process.h"

namespace filosim::test {
namespace {

namespace fs = std::filesystem;

TEST(Cli, VersionPrintsTheProjectVersion) {
  for (const char* flag : {"--version", "version"}) {
    const ProcessResult r = run_filosim({flag});
    EXPECT_EQ(r.exit_code, 0) << flag;
    EXPECT_EQ(r.out, "filosim " + std::string(version()) + "\n") << flag;
  }
}

TEST(Cli, HelpListsTheCommandsAndTheExitCodes) {
  for (const char* flag : {"--help", "-h", "help"}) {
    const ProcessResult r = run_filosim({flag});
    EXPECT_EQ(r.exit_code, 0) << flag;
    for (const char* text : {"filosim run SCENE -o OUT", "filosim validate SCENE", "--version",
                             "exit codes", "0 ", "1 ", "2 ", "130", "143"}) {
      EXPECT_NE(r.out.find(text), std::string::npos) << flag << " lacks '" << text << "'";
    }
  }
}

TEST(Cli, SubcommandHelpListsItsOptions) {
  for (const auto& args :
       std::vector<std::vector<std::string>>{{"help", "run"}, {"run", "--help"}, {"run", "-h"}}) {
    const ProcessResult r = run_filosim(args);
    EXPECT_EQ(r.exit_code, 0) << args[0] << ' ' << args[1];
    for (const char* option : {"--output", "--threads", "--force", "--quiet", "--help"}) {
      EXPECT_NE(r.out.find(option), std::string::npos)
          << args[0] << ' ' << args[1] << ": " << option;
    }
  }
  const ProcessResult v = run_filosim({"help", "validate"});
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_NE(v.out.find("filosim validate SCENE"), std::string::npos);
  EXPECT_EQ(v.out.find("--threads"), std::string::npos) << "validate has no --threads";
}

// Every bad command line exits with 2 and says what is wrong on stderr, touching nothing.
TEST(Cli, BadArgumentsExitWithTwoAndWriteNothing) {
  const fs::path dir = fresh_folder("cli-bad-arguments");
  const std::string scene = write_text(dir, "scene.toml", SmallScene{}.toml()).string();
  const std::string out = (dir / "out").string();
  const std::vector<std::vector<std::string>> cases = {
      {},
      {"simulate", scene},
      {"run"},
      {"run", scene},
      {"run", "-o", out},
      {"run", scene, "-o"},
      {"run", scene, scene, "-o", out},
      {"run", scene, "-o", out, "--threads", "-1"},
      {"run", scene, "-o", out, "--threads", "many"},
      {"run", scene, "-o", out, "--resume"},
      {"run", scene, "-o", out, "--bogus"},
      {"compare", scene, "-o", out, "--resume"},
      {"validate"},
      {"validate", scene, scene},
      {"validate", scene, "-o", out},
      {"help", "simulate"},
  };
  for (const auto& args : cases) {
    std::string line;
    for (const auto& a : args) line += a + " ";
    const ProcessResult r = run_filosim(args);
    EXPECT_EQ(r.exit_code, 2) << line;
    EXPECT_FALSE(r.err.empty()) << line;
    EXPECT_TRUE(r.out.empty()) << line << "printed " << r.out;
    EXPECT_FALSE(fs::exists(out)) << line;
  }
}

// compare has no --resume (its rigid run cannot be checkpointed): refused with the reason, not
// as an unknown option, before the scene is read.
TEST(Cli, CompareRefusesToResumeAndSaysWhy) {
  const fs::path dir = fresh_folder("cli-compare-resume");
  const std::string scene = write_text(dir, "scene.toml", SmallScene{}.toml()).string();
  const ProcessResult r = run_filosim({"compare", scene, "-o", (dir / "out").string(), "--resume"});
  EXPECT_EQ(r.exit_code, 2);
  for (const char* text : {"--resume: filosim compare cannot resume", "rigid run", "--force"}) {
    EXPECT_NE(r.err.find(text), std::string::npos) << text << " not in: " << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Cli, AMissingSceneFileExitsWithTwo) {
  const fs::path dir = fresh_folder("cli-missing-file");
  const std::string missing = (dir / "no-such-scene.toml").string();
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"run", missing, "-o", (dir / "out").string()}, {"validate", missing}}) {
    const ProcessResult r = run_filosim(args);
    EXPECT_EQ(r.exit_code, 2) << args[0];
    EXPECT_NE(r.err.find("no-such-scene.toml"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
}

int line_of(const std::string& text, const std::string& needle) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + text.find(needle), '\n'));
}

// "FILE:LINE:COLUMN: KEY: message", the form every diagnostic takes.
bool names_place_and_key(const std::string& err, const std::string& file, int line,
                         const std::string& key) {
  const std::regex place(file + ":" + std::to_string(line) + ":[0-9]+: " + key + ": ");
  return std::regex_search(err, place);
}

// A malformed scene: every error is reported with file, line, column and key path, and OUT is
// not created (not even the folder).
TEST(Cli, AMalformedSceneExitsWithTwoAndWritesNothing) {
  const fs::path dir = fresh_folder("cli-malformed");
  SmallScene s;
  s.extra = "[solver]\ntolerence = 1e-6\n";  // a typo, and above it a bad unit
  std::string text = s.toml();
  text.replace(text.find("\"10 kPa\""), 8, "\"10 kg\"");
  const fs::path scene = write_text(dir, "bad.toml", text);
  const fs::path out = dir / "out";
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"run", scene.string(), "-o", out.string()}, {"validate", scene.string()}}) {
    const ProcessResult r = run_filosim(args);
    EXPECT_EQ(r.exit_code, 2) << args[0];
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_TRUE(
        names_place_and_key(r.err, "bad\\.toml", line_of(text, "tolerence"), "solver\\.tolerence"))
        << r.err;
    EXPECT_NE(r.err.find("did you mean"), std::string::npos) << r.err;
    EXPECT_TRUE(names_place_and_key(r.err, "bad\\.toml", line_of(text, "\"10 kg\""),
                                    "materials\\.body\\.young"))
        << r.err;
    EXPECT_FALSE(fs::exists(out));
  }

  // Nor is an earlier run in OUT removed: it is replaced only by a run that starts.
  const fs::path earlier = dir / "earlier";
  fs::create_directories(earlier / "01");
  write_text(earlier, "run.json", "{}");
  write_text(earlier / "01", "t000.tif", "an earlier frame");
  EXPECT_EQ(run_filosim({"run", scene.string(), "-o", earlier.string()}).exit_code, 2);
  EXPECT_TRUE(fs::exists(earlier / "run.json"));
  EXPECT_TRUE(fs::exists(earlier / "01" / "t000.tif"));

  const fs::path broken = write_text(dir, "broken.toml", "format = 1\n[scene\nseed = 1\n");
  const ProcessResult b = run_filosim({"run", broken.string(), "-o", out.string()});
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_NE(b.err.find("broken.toml:2:"), std::string::npos) << b.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(run_filosim({"validate", broken.string()}).exit_code, 2);
}

// A bad -o is refused before anything is built: a folder of other files (bad input, 2), a
// file or a path through a file (cannot be written, 1; docs/outputs.md, "Exit codes").
TEST(Cli, ABadOutputFolderIsRefusedAndTouchesNothing) {
  const fs::path dir = fresh_folder("cli-bad-output");
  const std::string scene = write_text(dir, "scene.toml", SmallScene{}.toml()).string();
  const fs::path file = write_text(dir, "notes.txt", "precious");
  fs::create_directories(dir / "thesis");
  write_text(dir / "thesis", "chapter1.tex", "precious");
  for (const auto& [out, code] : {std::pair{file, 1}, {dir / "thesis", 2}, {file / "out", 1}}) {
    const ProcessResult r = run_filosim({"run", scene, "-o", out.string()}, 20.0);
    EXPECT_EQ(r.exit_code, code) << out << ": " << r.err;
    EXPECT_NE(r.err.find(out.string()), std::string::npos) << r.err;
  }
  EXPECT_TRUE(fs::exists(dir / "thesis" / "chapter1.tex"));
  EXPECT_EQ(fs::file_size(file), 8u);
}

}  // namespace
}  // namespace filosim::test
