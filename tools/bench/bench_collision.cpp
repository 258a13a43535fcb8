// Detection time per step of the proximity layer versus the number of primitives, 1k → 100k,
// split into refit, broadphase and narrowphase.
//
// The scene: two cells whose bodies (triangulated spheres 0.1 µm apart) hold 90 % of the
// primitives, and filopodia of 20 segments (r = 0.15 µm) rooted on them for the rest, half of
// them bending towards the other cell; every pair class on, alarm 0.3 µm. The triangles keep
// one size (about 0.5 µm edges, a cell body's mesh) and the bodies grow with the count, as
// larger scenes do; refining a fixed body instead would put ever more triangles within the
// alarm distance of each other.
// Each step deforms every node a little (a travelling wave of 0.02 µm) so that the trees are
// refitted for real. Each phase's time is the fastest of the steps (this machine is shared, and
// the fastest step is the one least disturbed); each is also printed relative to the smallest
// case's refit, and per primitive relative to the smallest case's total per primitive, so the
// scaling reads without a reference machine. It asserts nothing.
//
//   cmake --build build/<you> --target bench_collision && build/<you>/bin/bench_collision
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "collision/proximity_layer.h"

namespace {

using namespace filosim;

struct Body {
  Surface surface;
  Mat3X rest;
};

// A UV sphere of about `triangles` triangles (poles as fans).
Body sphere(int triangles, double radius, const Vec3& centre) {
  const int rings = std::max(3, static_cast<int>(std::sqrt(triangles / 4.0)));
  const int sectors = 2 * rings;
  Body b;
  std::vector<Vec3> p{centre + Vec3(0, 0, radius)};
  for (int i = 1; i < rings; ++i) {
    const double polar = std::numbers::pi * i / rings;
    for (int j = 0; j < sectors; ++j) {
      const double az = 2 * std::numbers::pi * j / sectors;
      p.push_back(centre + radius * Vec3(std::sin(polar) * std::cos(az),
                                         std::sin(polar) * std::sin(az), std::cos(polar)));
    }
  }
  p.push_back(centre - Vec3(0, 0, radius));
  const int south = static_cast<int>(p.size()) - 1;
  const auto at = [&](int ring, int j) { return 1 + (ring - 1) * sectors + (j % sectors); };
  std::vector<Vec3i> t;
  for (int j = 0; j < sectors; ++j) {
    t.emplace_back(0, at(1, j), at(1, j + 1));
    t.emplace_back(south, at(rings - 1, j + 1), at(rings - 1, j));
    for (int i = 1; i + 1 < rings; ++i) {
      t.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      t.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
  b.rest.resize(3, static_cast<Eigen::Index>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i) b.rest.col(static_cast<Eigen::Index>(i)) = p[i];
  b.surface.triangles.resize(3, static_cast<Eigen::Index>(t.size()));
  for (std::size_t i = 0; i < t.size(); ++i) {
    b.surface.triangles.col(static_cast<Eigen::Index>(i)) = t[i];
  }
  return b;
}

// A filopodium of 20 segments leaving the sphere (centre, radius) at the unit direction u,
// bending towards `towards`.
Mat3X filopodium(const Vec3& centre, double radius, const Vec3& u, const Vec3& towards) {
  Mat3X x(3, 21);
  Vec3 d = u, p = centre + radius * u;
  for (int i = 0; i <= 20; ++i) {
    x.col(i) = p;
    d = (d + 0.04 * towards).normalized();
    p += 0.25 * d;
  }
  return x;
}

void deform(const Mat3X& rest, int step, Mat3X& out) {
  for (Eigen::Index i = 0; i < rest.cols(); ++i) {
    const Vec3 r = rest.col(i);
    out.col(i) = r + 0.02 * std::sin(0.7 * r.x() + 0.5 * r.y() + 0.3 * step) * Vec3(0.3, 0.4, 1);
  }
}

struct Result {
  int primitives = 0;
  double contacts = 0, candidates = 0, gjk = 0, refit_ms = 0, broad_ms = 0, narrow_ms = 0;
};

Result run(int target, int steps) {
  const int chains = std::max(2, target / 10 / 20);
  const int per_body = (target - 20 * chains) / 2;
  // Area per triangle of ~0.5 µm edges (UV spheres: 2 triangles per quad of the grid).
  const double radius = std::sqrt(per_body * 0.12 / (4.0 * std::numbers::pi));
  const Body a = sphere(per_body, radius, Vec3::Zero());
  const Body b = sphere(per_body, radius, Vec3(2 * radius + 0.1, 0, 0));
  ProximityLayer layer({0.3, {true, true, true, true, true}});
  const int ia = layer.add_body(1, a.surface, a.rest);
  const int ib = layer.add_body(2, b.surface, b.rest);
  std::vector<Mat3X> rest;
  std::vector<int> ids;
  for (int k = 0; k < chains; ++k) {
    const bool first = k % 2 == 0;
    const double az = 2.0 * std::numbers::pi * k / chains, polar = 0.3 + 2.5 * (k % 7) / 7.0;
    const Vec3 u(std::sin(polar) * std::cos(az), std::sin(polar) * std::sin(az), std::cos(polar));
    const Vec3 centre = first ? Vec3::Zero() : Vec3(2 * radius + 0.1, 0, 0);
    const Vec3 towards = (k % 4 < 2 ? 1.0 : -1.0) * (first ? Vec3(1, 0, 0) : Vec3(-1, 0, 0));
    rest.push_back(filopodium(centre, radius, u, towards));
    ids.push_back(layer.add_chain(first ? 1 : 2, 0.15, rest.back(), {first ? ia : ib, -1}));
  }
  Result r;
  r.primitives =
      static_cast<int>(a.surface.triangles.cols() + b.surface.triangles.cols()) + 20 * chains;
  Mat3X xa = a.rest, xb = b.rest, xc;
  for (int s = 0; s < steps; ++s) {
    deform(a.rest, s, xa);
    deform(b.rest, s, xb);
    layer.set_positions(ia, xa);
    layer.set_positions(ib, xb);
    for (int k = 0; k < chains; ++k) {
      xc = rest[k];
      deform(rest[k], s, xc);
      layer.set_positions(ids[k], xc);
    }
    layer.detect();
    const DetectionFigures& t = layer.stats().last;
    const auto fastest = [&](double& best, double seconds) {
      best = s == 0 ? 1e3 * seconds : std::min(best, 1e3 * seconds);
    };
    fastest(r.refit_ms, t.refit_s);
    fastest(r.broad_ms, t.broadphase_s);
    fastest(r.narrow_ms, t.narrowphase_s);
  }
  const DetectionFigures& t = layer.stats().total;
  r.contacts = static_cast<double>(t.contacts) / steps;
  r.candidates = static_cast<double>(t.candidate_pairs) / steps;
  r.gjk = static_cast<double>(t.gjk_calls) / steps;
  return r;
}

}  // namespace

int main() {
  std::vector<Result> results;
  for (const int target : {1000, 3000, 10000, 30000, 100000}) {
    results.push_back(run(target, target >= 30000 ? 25 : 60));
  }
  const Result& base = results.front();
  const double base_per_k =
      (base.refit_ms + base.broad_ms + base.narrow_ms) / (base.primitives / 1000.0);
  std::printf("detection per step, all pair classes, alarm 0.3 um (times in ms on this machine)\n");
  std::printf("%10s %9s %9s %9s %9s %9s %9s %9s | %s\n", "primitives", "candidates", "gjk",
              "contacts", "refit", "broad", "narrow", "total",
              "relative to the smallest case's refit (refit/broad/narrow)");
  for (const Result& r : results) {
    const double total = r.refit_ms + r.broad_ms + r.narrow_ms;
    std::printf("%10d %9.0f %9.0f %9.0f %9.3f %9.3f %9.3f %9.3f | %7.1f %7.1f %7.1f\n",
                r.primitives, r.candidates, r.gjk, r.contacts, r.refit_ms, r.broad_ms, r.narrow_ms,
                total, r.refit_ms / base.refit_ms, r.broad_ms / base.refit_ms,
                r.narrow_ms / base.refit_ms);
  }
  std::printf("\nper primitive, relative to the smallest case's total per primitive (%.3f us)\n",
              base_per_k);
  std::printf("%10s %9s %9s %9s %9s\n", "primitives", "refit", "broad", "narrow", "total");
  for (const Result& r : results) {
    const double k = r.primitives / 1000.0;
    std::printf("%10d %9.2f %9.2f %9.2f %9.2f\n", r.primitives, r.refit_ms / k / base_per_k,
                r.broad_ms / k / base_per_k, r.narrow_ms / k / base_per_k,
                (r.refit_ms + r.broad_ms + r.narrow_ms) / k / base_per_k);
  }
  return 0;
}
