#pragma once
// Where the tests find the sources, the build folder and the filosim executable. The paths are
// compiled into one file (test_paths.cpp), not onto every test's command line: the compiler
// cache keys on the command line, so a clone in another folder then recompiles that file alone.
#include <string>

namespace filosim::test {

const std::string& source_dir();
const std::string& binary_dir();
const std::string& executable();

}  // namespace filosim::test
