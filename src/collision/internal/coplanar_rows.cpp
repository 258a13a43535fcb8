#include "collision/internal/coplanar_rows.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

namespace filosim {
namespace {

// Normals and plane offsets this close are one plane: faces of one flat side differ only by
// the rounding of their cross products and dot products.
constexpr double kSameNormal = 1e-9;  // 1 − cos of the angle
constexpr double kSameOffset = 1e-9;  // µm

bool against_obstacle(const Contact& c) { return c.b.kind == PrimitiveKind::obstacle; }

// The primitive side and the obstacle: the contacts a plane may repeat over.
std::tuple<int, int, int> owner(const Contact& c) {
  return {c.a.component, c.a.primitive, c.b.component};
}

bool same_plane(const Contact& x, const Contact& y) {
  return x.normal.dot(y.normal) > 1.0 - kSameNormal &&
         std::abs(x.normal.dot(x.b.point_um) - y.normal.dot(y.b.point_um)) < kSameOffset;
}

}  // namespace

void keep_one_row_per_plane(std::vector<Contact>& contacts) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    if (against_obstacle(contacts[i])) order.push_back(i);
  }
  if (order.size() < 2) return;
  // Contacts of one primitive and obstacle together, the smallest gap first (ties: earlier).
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    const auto oi = owner(contacts[i]), oj = owner(contacts[j]);
    if (oi != oj) return oi < oj;
    return contacts[i].gap_um < contacts[j].gap_um;
  });
  std::vector<char> keep(contacts.size(), 1);
  for (std::size_t k = 0; k < order.size();) {
    std::size_t end = k;
    while (end < order.size() && owner(contacts[order[end]]) == owner(contacts[order[k]])) ++end;
    // Within one owner: a contact goes if a kept one before it (smaller gap) is on its plane.
    for (std::size_t i = k; i < end; ++i) {
      for (std::size_t j = k; j < i; ++j) {
        if (keep[order[j]] && same_plane(contacts[order[j]], contacts[order[i]])) {
          keep[order[i]] = 0;
          break;
        }
      }
    }
    k = end;
  }
  std::size_t out = 0;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    if (keep[i]) contacts[out++] = contacts[i];
  }
  contacts.resize(out);
}

}  // namespace filosim
