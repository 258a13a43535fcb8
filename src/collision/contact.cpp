#include "collision/contact.h"

namespace filosim {

const char* to_string(PairClass c) {
  switch (c) {
    case PairClass::body_body: return "body-body";
    case PairClass::body_filopodium: return "body-filopodium";
    case PairClass::filopodium_filopodium: return "filopodium-filopodium";
    case PairClass::self: return "self";
    case PairClass::obstacle: return "obstacle";
  }
  return "?";
}

}  // namespace filosim
