#include "collision/internal/nearest_pairs.h"

#include <cstdint>
#include <unordered_map>

namespace filosim {
namespace {

std::uint64_t triangle_key(const ContactSide& s) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(s.component)) << 32) |
         static_cast<std::uint32_t>(s.primitive);
}

}  // namespace

void keep_nearest_triangle_pairs(std::vector<Contact>& contacts) {
  // The index of each triangle's nearest pair.
  std::unordered_map<std::uint64_t, std::size_t> nearest;
  const auto consider = [&](const ContactSide& side, std::size_t i) {
    auto [it, inserted] = nearest.try_emplace(triangle_key(side), i);
    if (!inserted && contacts[i].gap_um < contacts[it->second].gap_um) it->second = i;
  };
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    if (!contacts[i].between_surfaces()) continue;
    consider(contacts[i].a, i);
    consider(contacts[i].b, i);
  }
  if (nearest.empty()) return;
  std::vector<char> keep(contacts.size(), 0);
  for (std::size_t i = 0; i < contacts.size(); ++i) keep[i] = !contacts[i].between_surfaces();
  for (const auto& [key, i] : nearest) keep[i] = 1;
  std::size_t out = 0;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    if (keep[i]) contacts[out++] = contacts[i];
  }
  contacts.resize(out);
}

}  // namespace filosim
