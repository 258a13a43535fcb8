#include "rigid/pair_filter.h"

#include <BulletCollision/CollisionDispatch/btCollisionObject.h>

namespace filosim::rigid {
namespace {

std::pair<btCollisionObject*, btCollisionObject*> ordered(btCollisionObject* a,
                                                          btCollisionObject* b) {
  return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
}

}  // namespace

PairFilter::PairFilter(const CollisionClasses& classes, std::vector<Kind> kinds,
                       std::vector<int> cells)
    : classes_(classes), kinds_(std::move(kinds)), cells_(std::move(cells)) {}

std::string PairFilter::pair_class(int a, int b) const {
  const Kind ka = kind(a), kb = kind(b);
  if (ka == Kind::obstacle || kb == Kind::obstacle) return "obstacle";
  if (cell(a) == cell(b)) return "self";
  if (ka == Kind::body && kb == Kind::body) return "body-body";
  if (ka == Kind::chain && kb == Kind::chain) return "filopodium-filopodium";
  return "body-filopodium";
}

bool PairFilter::class_allows(const btCollisionObject& a, const btCollisionObject& b) const {
  const int ca = a.getUserIndex(), cb = b.getUserIndex();
  if (ca < 0 || cb < 0) return false;
  const std::string c = pair_class(ca, cb);
  if (c == "obstacle") {
    return classes_.obstacle && !(kind(ca) == Kind::obstacle && kind(cb) == Kind::obstacle);
  }
  if (c == "self") {
    // Segments of one chain: never with themselves or their neighbours (joined).
    if (ca == cb && std::abs(a.getUserIndex2() - b.getUserIndex2()) <= 1) return false;
    return classes_.self && !(kind(ca) == Kind::body && kind(cb) == Kind::body);
  }
  if (c == "body-body") return classes_.body_body;
  if (c == "filopodium-filopodium") return classes_.filopodium_filopodium;
  return classes_.body_filopodium;
}

bool PairFilter::needBroadphaseCollision(btBroadphaseProxy* pa, btBroadphaseProxy* pb) const {
  auto* a = static_cast<btCollisionObject*>(pa->m_clientObject);
  auto* b = static_cast<btCollisionObject*>(pb->m_clientObject);
  if (!class_allows(*a, *b)) return false;
  return excluded_.count(ordered(a, b)) == 0;
}

void PairFilter::exclude(btCollisionObject& a, btCollisionObject& b) {
  excluded_.insert(ordered(&a, &b));
}

}  // namespace filosim::rigid
