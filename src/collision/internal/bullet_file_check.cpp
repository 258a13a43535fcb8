#include "collision/internal/bullet_file_check.h"

#include <LinearMath/btSerializer.h>

#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

namespace filosim {
namespace {

// Reads the library's own DNA (trusted): the byte length of each struct, by struct number.
// Layout: "SDNA" "NAME" n names "TYPE" n types "TLEN" n shorts "STRC" n structs, each
// (type, field count, field pairs), every part aligned to 4 bytes.
class Dna {
 public:
  Dna(const char* data, int size) : text_(data, static_cast<std::size_t>(size)) {
    std::size_t at = 8;  // "SDNANAME"
    skip_strings(at);
    at += 4;  // "TYPE"
    const int types = skip_strings(at);
    at += 4;  // "TLEN"
    std::vector<std::int16_t> lengths(static_cast<std::size_t>(types));
    std::memcpy(lengths.data(), text_.data() + at, lengths.size() * 2);
    at += (lengths.size() * 2 + 3) & ~std::size_t{3};
    at += 4;  // "STRC"
    const int structs = read<std::int32_t>(at);
    for (int s = 0; s < structs; ++s) {
      const auto type = read<std::int16_t>(at);
      const auto fields = read<std::int16_t>(at);
      at += 4 * static_cast<std::size_t>(fields);
      struct_lengths_.push_back(lengths[static_cast<std::size_t>(type)]);
    }
  }
  std::string_view text() const { return text_; }
  int struct_count() const { return static_cast<int>(struct_lengths_.size()); }
  long struct_length(int s) const { return struct_lengths_[static_cast<std::size_t>(s)]; }

 private:
  template <typename T>
  T read(std::size_t& at) const {
    T v;
    std::memcpy(&v, text_.data() + at, sizeof v);
    at += sizeof v;
    return v;
  }
  int skip_strings(std::size_t& at) const {
    const int n = read<std::int32_t>(at);
    for (int i = 0; i < n; ++i) at = text_.find('\0', at) + 1;
    at = (at + 3) & ~std::size_t{3};
    return n;
  }
  std::string_view text_;
  std::vector<long> struct_lengths_;
};

}  // namespace

void check_bullet_file_layout(const std::string& bytes, const SourceLocation& where) {
  const auto fail = [&](const std::string& why) {
    throw InputError(where, "not a .bullet file as Bullet's serializer writes it: " + why);
  };
  // "BULLET", f(loat) or d(ouble), '-' 8-byte or '_' 4-byte pointers, v little endian, version.
  if (bytes.size() < 12 || bytes.compare(0, 6, "BULLET") != 0) fail("no BULLET header");
  if (bytes[7] != '-' && bytes[7] != '_') fail("unknown pointer size in the header");
  if (bytes[8] != 'v') fail("big-endian files are not supported");
  const bool wide = bytes[7] == '-';
  const Dna dna(wide ? sBulletDNAstr64 : sBulletDNAstr, wide ? sBulletDNAlen64 : sBulletDNAlen);

  // Chunks: code, length, the writer's pointer, struct number, struct count; then the data.
  const std::size_t header = wide ? 24 : 20;
  std::size_t dna_at = std::string::npos;
  std::size_t at = 12;
  // The chunks run to the end of the file or to an ENDB chunk.
  while (at < bytes.size()) {
    if (bytes.size() - at < header) fail("a chunk header runs past the end of the file");
    const std::string_view code(bytes.data() + at, 4);
    std::int32_t length, struct_number, count;
    std::memcpy(&length, bytes.data() + at + 4, 4);
    std::memcpy(&struct_number, bytes.data() + at + header - 8, 4);
    std::memcpy(&count, bytes.data() + at + header - 4, 4);
    const std::size_t data = at + header;
    if (code == "ENDB") break;
    if (length < 0 || static_cast<std::size_t>(length) > bytes.size() - data) {
      fail("chunk at byte " + std::to_string(at) + " runs past the end of the file");
    }
    if (code == "DNA1") {
      if (dna_at != std::string::npos) fail("two DNA chunks");
      if (std::string_view(bytes.data() + data, static_cast<std::size_t>(length)) != dna.text()) {
        fail("its DNA (the struct layout) is not this Bullet's");
      }
      dna_at = at;
    } else if (struct_number >= 0) {
      if (struct_number >= dna.struct_count() || count < 0 ||
          count * dna.struct_length(struct_number) > length) {
        fail("chunk at byte " + std::to_string(at) + " does not hold the structs it names");
      }
    } else if (length == 0 || bytes[data + static_cast<std::size_t>(length) - 1] != '\0') {
      fail("chunk at byte " + std::to_string(at) + " holds a name that does not end");
    }
    at = data + static_cast<std::size_t>(length);
  }
  if (dna_at == std::string::npos) fail("no DNA chunk");
  // bParse finds the DNA (and the data's start) by searching the whole file for these markers.
  if (bytes.find("DNA1") != dna_at || bytes.find("SDNANAME") != dna_at + header ||
      bytes.find("SDNANAME", dna_at + header + 1) != std::string::npos ||
      bytes.find("REND") != std::string::npos) {
    fail("a chunk's data holds one of the loader's markers (DNA1, SDNANAME, REND)");
  }
}

}  // namespace filosim
