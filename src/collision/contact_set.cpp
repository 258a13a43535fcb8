#include "collision/contact_set.h"

#include <algorithm>
#include <stdexcept>

#include "collision/internal/coplanar_rows.h"
#include "collision/internal/nearest_pairs.h"

namespace filosim {

ContactSet::ContactSet(std::unique_ptr<ProximityLayer> layer) : layer_(std::move(layer)) {
  if (!layer_) throw std::invalid_argument("a contact set needs a proximity layer");
}

void ContactSet::hold() {
  const std::vector<Contact>& detected = layer_->detect();
  held_.assign(detected.begin(), detected.end());
}

const std::vector<Contact>& ContactSet::measure() {
  const std::vector<Contact>& detected = layer_->detect();
  contacts_.assign(detected.begin(), detected.end());
  found_.clear();
  for (const Contact& c : contacts_) found_.push_back(c.primitives());
  std::sort(found_.begin(), found_.end());
  missed_.clear();
  for (const Contact& c : held_) {
    if (!std::binary_search(found_.begin(), found_.end(), c.primitives())) missed_.push_back(c);
  }
  remeasured_ = static_cast<int>(missed_.size());
  layer_->measure(missed_, contacts_);
  // A held pair with a filopodium whose normal turned against its start's keeps the start's
  // linearisation (contact_set.h).
  const auto by_pair = [](const Contact& x, const Contact& y) {
    return x.primitives() < y.primitives();
  };
  held_filopodium_.clear();
  for (const Contact& c : held_) {
    if (c.with_filopodium()) held_filopodium_.push_back(c);
  }
  std::sort(held_filopodium_.begin(), held_filopodium_.end(), by_pair);
  turned_.clear();
  starts_.clear();
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    const Contact& c = contacts_[k];
    if (!c.with_filopodium()) continue;
    const auto at = std::lower_bound(held_filopodium_.begin(), held_filopodium_.end(), c, by_pair);
    if (at == held_filopodium_.end() || !(at->primitives() == c.primitives())) continue;
    if (c.normal.dot(at->normal) >= 0) continue;
    turned_.push_back(k);
    starts_.push_back(*at);
  }
  carried_.clear();
  layer_->carry(starts_, carried_);
  for (std::size_t i = 0; i < turned_.size(); ++i) contacts_[turned_[i]] = carried_[i];
  keep_one_row_per_plane(contacts_);
  keep_nearest_triangle_pairs(contacts_);
  return contacts_;
}

}  // namespace filosim
