#pragma once
// Incremental base64 decoding (RFC 4648) for VTK's binary arrays. Decodes quantum by quantum,
// so padding in the middle of the text is accepted: VTK and meshio write an array's size
// header either in the same base64 stream as its data or as a separate, padded one.
#include <string>
#include <string_view>

namespace filosim {

class Base64Decoder {
 public:
  /// Decodes `text` from byte `begin`; whitespace is skipped.
  Base64Decoder(std::string_view text, std::size_t begin) : text_(text), pos_(begin) {}

  /// Appends the next `count` decoded bytes to `out`; false if the text ends first or holds a
  /// character outside the base64 alphabet (then `out` holds what was decoded).
  bool read(std::size_t count, std::string& out);

 private:
  bool decode_quantum();

  std::string_view text_;
  std::size_t pos_;
  std::string pending_;  // decoded, not yet handed out
};

}  // namespace filosim
