#include "common/version.h"

namespace filosim {

std::string_view version() { return FILOSIM_VERSION; }

}  // namespace filosim
