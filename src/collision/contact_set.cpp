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
  keep_one_row_per_plane(contacts_);
  keep_nearest_triangle_pairs(contacts_);
  return contacts_;
}

}  // namespace filosim
