#include "geometry/base64_decoder.h"

namespace filosim {
namespace {

int sextet(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

}  // namespace

bool Base64Decoder::decode_quantum() {
  char q[4];
  for (int k = 0; k < 4; ++k) {
    while (pos_ < text_.size() && is_space(text_[pos_])) ++pos_;
    if (pos_ >= text_.size()) return false;
    q[k] = text_[pos_++];
  }
  int v[4];
  int padding = 0;
  for (int k = 0; k < 4; ++k) {
    if (q[k] == '=' && k >= 2) {
      v[k] = 0;
      ++padding;
    } else if (padding > 0 || (v[k] = sextet(q[k])) < 0) {
      return false;
    }
  }
  const unsigned bits = (static_cast<unsigned>(v[0]) << 18) | (static_cast<unsigned>(v[1]) << 12) |
                        (static_cast<unsigned>(v[2]) << 6) | static_cast<unsigned>(v[3]);
  pending_ += static_cast<char>((bits >> 16) & 0xff);
  if (padding < 2) pending_ += static_cast<char>((bits >> 8) & 0xff);
  if (padding < 1) pending_ += static_cast<char>(bits & 0xff);
  return true;
}

bool Base64Decoder::read(std::size_t count, std::string& out) {
  while (pending_.size() < count) {
    if (!decode_quantum()) {
      out += pending_;
      pending_.clear();
      return false;
    }
  }
  out.append(pending_, 0, count);
  pending_.erase(0, count);
  return true;
}

}  // namespace filosim
