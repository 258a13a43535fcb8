#include "support/interpenetration_audit.h"

#include <algorithm>
#include <array>
#include <map>
#include <memory>

#include "support/audit_body.h"
#include "support/audit_geometry.h"

namespace filosim::test {

Mat3Xi boundary_triangles(const Mat4Xi& tets) {
  // Faces opposite vertex k, ordered so that they face away from it for positive tetrahedra.
  static constexpr int kFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  std::map<std::array<int, 3>, std::pair<int, std::array<int, 3>>> faces;
  for (Eigen::Index e = 0; e < tets.cols(); ++e) {
    for (const auto& f : kFaces) {
      const std::array<int, 3> face{tets(f[0], e), tets(f[1], e), tets(f[2], e)};
      std::array<int, 3> key = face;
      std::sort(key.begin(), key.end());
      auto [it, inserted] = faces.try_emplace(key, 0, face);
      ++it->second.first;
    }
  }
  std::vector<std::array<int, 3>> once;
  for (const auto& [key, value] : faces) {
    if (value.first == 1) once.push_back(value.second);
  }
  Mat3Xi out(3, static_cast<Eigen::Index>(once.size()));
  for (std::size_t i = 0; i < once.size(); ++i) {
    out.col(static_cast<Eigen::Index>(i)) << once[i][0], once[i][1], once[i][2];
  }
  return out;
}

namespace {

std::string body_name(int cell) { return "cell" + std::to_string(cell); }
std::string chain_name(const AuditChain& c) {
  return "cell" + std::to_string(c.cell) + ".fil" + std::to_string(c.label);
}

Box chain_bounds(const AuditChain& c) {
  Box b;
  for (Eigen::Index i = 0; i < c.nodes.cols(); ++i) b.extend(Vec3(c.nodes.col(i)));
  return b.inflated(c.radius_um);
}

// How deep the surface of `a` reaches into `b` (≤ 0: minus the depth), searching the
// triangles of a that have a node inside b or cross b's boundary.
double deepest_point(const IndexedBody& a, const IndexedBody& b, double tolerance) {
  double best = 0.0;
  const Mat3Xi& t = a.triangles();
  for (Eigen::Index k = 0; k < t.cols(); ++k) {
    if (!a.triangle_box(static_cast<int>(k)).overlaps(b.bounds())) continue;
    const Vec3 p0 = a.node(t(0, k)), p1 = a.node(t(1, k)), p2 = a.node(t(2, k));
    const bool involved = b.contains(p0) || b.contains(p1) || b.contains(p2) ||
                          b.triangle_distance(p0, p1, p2, 1e-300) == 0.0;
    if (!involved) continue;
    for (const Vec3& p : {p0, p1, p2}) best = std::min(best, b.signed_distance(p));
    a.minimise_over_triangle(p0, p1, p2, tolerance, best);
  }
  return best;
}

bool any_surface_node_inside(const IndexedBody& a, const IndexedBody& b) {
  for (const int i : a.surface_nodes()) {
    const Vec3 p = a.node(i);
    if (b.bounds().contains(p) && b.contains(p)) return true;
  }
  return false;
}

double body_body(const IndexedBody& a, const IndexedBody& b, const AuditSettings& s) {
  if (a.bounds().distance(b.bounds()) >= s.reach_um) return s.reach_um;
  double gap = s.reach_um;
  const Box reach_of_b = b.bounds().inflated(s.reach_um);
  const Mat3Xi& t = a.triangles();
  for (Eigen::Index k = 0; k < t.cols(); ++k) {
    if (!a.triangle_box(static_cast<int>(k)).overlaps(reach_of_b)) continue;
    gap = b.triangle_distance(a.node(t(0, k)), a.node(t(1, k)), a.node(t(2, k)), gap);
  }
  if (gap > 0.0 && !any_surface_node_inside(a, b) && !any_surface_node_inside(b, a)) return gap;
  return std::min(deepest_point(a, b, s.depth_tolerance_um),
                  deepest_point(b, a, s.depth_tolerance_um));
}

double chain_body(const AuditChain& f, const IndexedBody& b, const AuditSettings& s) {
  if (chain_bounds(f).distance(b.bounds()) >= s.reach_um) return s.reach_um;
  double best = s.reach_um + f.radius_um;  // axis to surface, over segments outside the body
  double inside = std::numeric_limits<double>::infinity();  // signed, over segments reaching in
  for (Eigen::Index i = 0; i + 1 < f.nodes.cols(); ++i) {
    const Vec3 p0 = f.nodes.col(i), p1 = f.nodes.col(i + 1);
    const double d = b.segment_distance(p0, p1, best);
    if (d > 0.0 && !b.contains(p0) && !b.contains(p1)) {
      best = std::min(best, d);
      continue;
    }
    for (const Vec3& p : {p0, p1}) inside = std::min(inside, b.signed_distance(p));
    b.minimise_over_segment(p0, p1, s.depth_tolerance_um, inside);
  }
  return std::min(best, inside) - f.radius_um;
}

double chain_chain(const AuditChain& f, const AuditChain& g, const AuditSettings& s) {
  const double radii = f.radius_um + g.radius_um;
  if (chain_bounds(f).distance(chain_bounds(g)) >= s.reach_um) return s.reach_um;
  double best = s.reach_um + radii;
  for (Eigen::Index i = 0; i + 1 < f.nodes.cols(); ++i) {
    for (Eigen::Index j = 0; j + 1 < g.nodes.cols(); ++j) {
      best = std::min(best, segment_segment_distance(f.nodes.col(i), f.nodes.col(i + 1),
                                                     g.nodes.col(j), g.nodes.col(j + 1)));
    }
  }
  return best - radii;
}

void keep(std::vector<PairSeparation>& out, const char* pair_class, std::string a, std::string b,
          double distance, const AuditSettings& s) {
  if (distance >= s.reach_um) return;
  out.push_back({pair_class, std::move(a), std::move(b), distance});
}

// The chain without its root neighbourhood: from its second node on. Its first segment starts
// on its own body's surface and, leaving it at up to the generator's spread from the normal, its
// capsule dips into the body there by construction; beyond it the capsule must be clear.
AuditChain beyond_root(const AuditChain& f) {
  AuditChain g = f;
  g.nodes = f.nodes.rightCols(std::max<Eigen::Index>(f.nodes.cols() - 1, 0));
  return g;
}

}  // namespace

std::vector<PairSeparation> audit_frame(const AuditFrame& frame, const AuditSettings& s) {
  std::vector<std::unique_ptr<IndexedBody>> bodies;
  for (const AuditBody& b : frame.bodies) bodies.push_back(std::make_unique<IndexedBody>(b));
  std::vector<PairSeparation> out;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const int ci = frame.bodies[i].cell;
    for (std::size_t j = i + 1; j < bodies.size(); ++j) {
      const int cj = frame.bodies[j].cell;
      if (ci != cj)
        keep(out, "body-body", body_name(ci), body_name(cj), body_body(*bodies[i], *bodies[j], s),
             s);
    }
    for (const AuditChain& f : frame.chains) {
      if (f.cell != ci) {
        keep(out, "body-filopodium", body_name(ci), chain_name(f), chain_body(f, *bodies[i], s), s);
      } else if (f.nodes.cols() > 2) {
        keep(out, "self", body_name(ci), chain_name(f), chain_body(beyond_root(f), *bodies[i], s),
             s);
      }
    }
  }
  for (std::size_t i = 0; i < frame.chains.size(); ++i) {
    for (std::size_t j = i + 1; j < frame.chains.size(); ++j) {
      const AuditChain &f = frame.chains[i], &g = frame.chains[j];
      keep(out, f.cell != g.cell ? "filopodium-filopodium" : "self", chain_name(f), chain_name(g),
           chain_chain(f, g, s), s);
    }
  }
  return out;
}

}  // namespace filosim::test
