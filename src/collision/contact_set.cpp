#include "collision/contact_set.h"

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "collision/internal/coplanar_rows.h"
#include "collision/internal/nearest_pairs.h"

namespace filosim {

ContactSet::ContactSet(std::unique_ptr<ProximityLayer> layer) : layer_(std::move(layer)) {
  if (!layer_) throw std::invalid_argument("a contact set needs a proximity layer");
}

namespace {

bool by_pair(const Contact& x, const Contact& y) { return x.primitives() < y.primitives(); }

}  // namespace

void ContactSet::hold() {
  const std::vector<Contact>& detected = layer_->detect();
  held_.assign(detected.begin(), detected.end());
  // The held pairs with a filopodium, by pair, for measure(): sorted here, beside the free
  // motion, rather than on the step's critical path.
  held_filopodium_.clear();
  for (const Contact& c : held_) {
    if (c.with_filopodium()) held_filopodium_.push_back(c);
  }
  std::sort(held_filopodium_.begin(), held_filopodium_.end(), by_pair);
}

void ContactSet::carry_all_pairs_of(int component) {
  if (component < 0 || component >= layer_->component_count()) {
    throw std::out_of_range("no proximity component " + std::to_string(component));
  }
  carried_components_.resize(static_cast<std::size_t>(layer_->component_count()), 0);
  carried_components_[static_cast<std::size_t>(component)] = 1;
}

bool ContactSet::carries_all_pairs_of(int component) const {
  return component >= 0 && static_cast<std::size_t>(component) < carried_components_.size() &&
         carried_components_[static_cast<std::size_t>(component)];
}

bool ContactSet::always_carried(const Contact& c) const {
  const auto of = [this](const ContactSide& s) {
    return s.kind == PrimitiveKind::segment && carries_all_pairs_of(s.component);
  };
  return of(c.a) || of(c.b);
}

const std::vector<Contact>& ContactSet::measure() {
  // The held pairs with a filopodium (by pair, from hold()): those of an always carried one are
  // its only contacts, carried; the others are carried where their normal turned
  // (contact_set.h).
  const auto held_record = [&](const Contact& c) -> const Contact* {
    const auto at = std::lower_bound(held_filopodium_.begin(), held_filopodium_.end(), c, by_pair);
    return at != held_filopodium_.end() && at->primitives() == c.primitives() ? &*at : nullptr;
  };
  contacts_.clear();
  found_.clear();
  // The always carried components' pairs are left out of the detection.
  for (const Contact& c : layer_->detect(carried_components_)) {
    contacts_.push_back(c);
    found_.push_back(c.primitives());
  }
  std::sort(found_.begin(), found_.end());
  missed_.clear();
  starts_.clear();
  for (const Contact& c : held_) {
    if (always_carried(c)) {
      starts_.push_back(c);
    } else if (!std::binary_search(found_.begin(), found_.end(), c.primitives())) {
      missed_.push_back(c);
    }
  }
  remeasured_ = static_cast<int>(missed_.size());
  layer_->measure(missed_, contacts_);
  turned_.clear();
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    const Contact& c = contacts_[k];
    if (!c.with_filopodium()) continue;
    const Contact* start = held_record(c);
    if (start == nullptr || c.normal.dot(start->normal) >= 0) continue;
    turned_.push_back(k);
    starts_.push_back(*start);
  }
  carried_.clear();
  layer_->carry(starts_, carried_);
  // The always carried first (appended), then the turned ones in place.
  const std::size_t always = starts_.size() - turned_.size();
  for (std::size_t i = 0; i < turned_.size(); ++i) contacts_[turned_[i]] = carried_[always + i];
  contacts_.insert(contacts_.end(), carried_.begin(),
                   carried_.begin() + static_cast<std::ptrdiff_t>(always));
  keep_one_row_per_plane(contacts_);
  keep_nearest_triangle_pairs(contacts_);
  return contacts_;
}

}  // namespace filosim
