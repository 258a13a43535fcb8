#include "collision/internal/gjk_query.h"

#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>

namespace filosim {

GjkQuery::GjkQuery() { simplex_.setEqualVertexThreshold(kEqualVertexThresholdUm2); }

GjkQuery::Result GjkQuery::closest(const btConvexShape& a, const btTransform& ta,
                                   const btConvexShape& b, const btTransform& tb,
                                   double max_distance_um) {
  ++gjk_calls_;
  btGjkPairDetector detector(&a, &b, &simplex_, &epa_);
  btGjkPairDetector::ClosestPointInput input;
  input.m_transformA = ta;
  input.m_transformB = tb;
  const double reach = max_distance_um + a.getMargin() + b.getMargin();
  input.m_maximumDistanceSquared = reach * reach;
  btPointCollector out;
  const long epa_before = epa_.calls;
  detector.getClosestPoints(input, out, nullptr);
  Result r;
  r.used_epa = epa_.calls != epa_before;
  if (!out.m_hasResult || !(out.m_distance < max_distance_um)) return r;
  r.found = true;
  r.normal_on_b = from_bt(out.m_normalOnBInWorld).normalized();
  r.point_on_b = from_bt(out.m_pointInWorld);
  r.distance = out.m_distance;
  r.point_on_a = r.point_on_b + r.normal_on_b * r.distance;
  return r;
}

}  // namespace filosim
