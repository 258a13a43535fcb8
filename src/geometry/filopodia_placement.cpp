#include "geometry/filopodia_placement.h"

#include <algorithm>
#include <map>
#include <sstream>

#include "geometry/cell_body.h"
#include "geometry/filopodium_builder.h"
#include "geometry/surface_normals.h"

namespace filosim {
namespace {

// Why tries of one filopodium were rejected, for the message when all fail.
struct Rejections {
  int spacing = 0;
  int itself = 0;
  std::map<int, int> by_cell;    // 0-based cell -> count (its body and its filopodia)
  std::map<int, int> filopodia;  // 0-based cell -> count (its filopodia only)
  std::map<int, std::pair<int, double>> obstacles;  // obstacle index -> count, smallest gap

  void add(const Conflict& c) {
    if (c.with == Conflict::With::itself) {
      ++itself;
    } else if (c.with == Conflict::With::obstacle) {
      auto [it, added] = obstacles.emplace(c.cell, std::pair{1, c.gap_um});
      if (!added) it->second = {it->second.first + 1, std::min(it->second.second, c.gap_um)};
    } else {
      ++by_cell[c.cell];
      if (c.with == Conflict::With::filopodium) ++filopodia[c.cell];
    }
  }
};

// "radius 3 µm, length 2.5 µm": what a rejected filopodium was drawn with, since a size the
// body cannot hold is the usual reason that every placement fails.
std::string size_words(const FilopodiumAttributes& a) {
  std::ostringstream s;
  s.precision(3);
  s << "radius " << a.radius_um << " µm, length " << a.shape.length_um << " µm";
  return s.str();
}

class CellPlacer {
 public:
  CellPlacer(const Scene& scene, std::size_t cell_index, const CellGeometry& body,
             ClearanceWorld& world)
      : scene_(scene),
        index_(cell_index),
        cell_(scene.cells[cell_index]),
        body_(body),
        world_(world),
        stream_(cell_stream(scene, cell_)),
        sampler_(body.mesh.rest_positions, body.surface),
        normals_(vertex_normals(body.mesh.rest_positions, body.surface)) {}

  std::vector<FilopodiumGeometry> place(int first_label) {
    const FilopodiaSpec& spec = cell_.filopodia;
    std::vector<FilopodiumGeometry> out;
    for (std::size_t j = 0; j < cell_.explicit_filopodia.size(); ++j) {
      out.push_back(place_explicit(j, first_label + spec.count + static_cast<int>(j)));
    }
    for (int i = 0; i < spec.count; ++i) out.push_back(place_generated(i, first_label + i));
    std::sort(out.begin(), out.end(),
              [](const auto& a, const auto& b) { return a.label < b.label; });
    for (std::size_t k = 0; k < out.size(); ++k) out[k].index_in_cell = static_cast<int>(k);
    return out;
  }

 private:
  FilopodiumGeometry place_generated(int i, int label) {
    const FilopodiaSpec& spec = cell_.filopodia;
    const RandomStream s = stream_.child("filopodium", static_cast<std::uint64_t>(i));
    const FilopodiumAttributes a =
        draw_attributes(spec.length_um, spec.radius_um, spec.bend_rad, spec.segment_length_um,
                        spec.tip_force, s.child("shape"));
    Rejections why;
    for (int k = 0; k < kFilopodiumTries; ++k) {
      RandomStream r = s.child("try", static_cast<std::uint64_t>(k));
      Placement p;
      p.root = sampler_.sample(r);
      if (too_close_to_roots(p.root.position)) {
        ++why.spacing;
        continue;
      }
      const Vec3 normal =
          interpolated_normal(normals_, body_.surface, p.root.triangle, p.root.barycentric);
      p.tangent = sample_cap(normal, spec.spread_rad, r);
      p.bend_normal = sample_perpendicular(p.tangent, r);
      if (auto f = try_placement(a, p, label, why)) {
        f->material = spec.material;
        f->root = spec.root;
        f->tip_force = spec.tip_force;
        return *f;
      }
    }
    fail("filopodium " + std::to_string(label) + " (generated, " + std::to_string(i + 1) + " of " +
             std::to_string(spec.count) + "; " + size_words(a) + ")",
         kFilopodiumTries, why);
  }

  FilopodiumGeometry place_explicit(std::size_t j, int label) {
    const ExplicitFilopodiumSpec& e = cell_.explicit_filopodia[j];
    const RandomStream s = stream_.child("explicit_filopodium", j);
    const FilopodiumAttributes a = draw_attributes(
        Range{e.length_um, e.length_um}, Range{e.radius_um, e.radius_um},
        Range{e.bend_rad, e.bend_rad}, e.segment_length_um, e.tip_force, s.child("shape"));
    const std::string what = "explicit filopodium " + std::to_string(j + 1) + " (label " +
                             std::to_string(label) + "; " + size_words(a) + ")";
    Placement p;
    p.tangent = e.direction.normalized();
    if (!(e.direction.norm() > 0)) fail_at(e, what + ": direction must not be zero");
    const auto root =
        ray_exit(body_.mesh.rest_positions, body_.surface, body_.rest_centroid_um, p.tangent);
    if (!root)
      fail_at(e, what + ": the ray from the centroid along direction does not leave the body");
    p.root = *root;
    Rejections why;
    // Without bend, only the (irrelevant) bending plane would change between tries.
    const int tries = e.bend_rad > 0 ? kFilopodiumTries : 1;
    for (int k = 0; k < tries; ++k) {
      RandomStream r = s.child("try", static_cast<std::uint64_t>(k));
      p.bend_normal = sample_perpendicular(p.tangent, r);
      if (auto f = try_placement(a, p, label, why)) {
        f->material = e.material.empty() ? cell_.filopodia.material : e.material;
        f->root = e.root;
        f->tip_force = e.tip_force;
        return *f;
      }
    }
    fail(what, tries, why, &e.where);
  }

  std::optional<FilopodiumGeometry> try_placement(const FilopodiumAttributes& a, const Placement& p,
                                                  int label, Rejections& why) {
    FilopodiumGeometry f = build_filopodium(body_, a, p);
    if (const auto c =
            world_.filopodium_conflict(static_cast<int>(index_), f.rest_positions, f.radius_um)) {
      why.add(*c);
      return std::nullopt;
    }
    f.label = label;
    f.cell = cell_.label;
    world_.add_filopodium(static_cast<int>(index_), label, f.rest_positions, f.radius_um);
    roots_.push_back(f.rest_positions.col(0));
    return f;
  }

  bool too_close_to_roots(const Vec3& p) const {
    const double d = cell_.filopodia.min_spacing_um;
    return std::any_of(roots_.begin(), roots_.end(),
                       [&](const Vec3& r) { return (r - p).norm() < d; });
  }

  [[noreturn]] void fail_at(const ExplicitFilopodiumSpec& e, const std::string& message) const {
    SourceLocation where =
        e.where.file.empty() && e.where.key_path.empty() ? cell_location(cell_) : e.where;
    throw InputError(where, cell_title(cell_) + ": " + message);
  }

  [[noreturn]] void fail(const std::string& what, int tries, const Rejections& why,
                         const SourceLocation* where = nullptr) const;

  const Scene& scene_;
  std::size_t index_;
  const CellSpec& cell_;
  const CellGeometry& body_;
  ClearanceWorld& world_;
  RandomStream stream_;
  AreaSampler sampler_;
  Mat3X normals_;
  std::vector<Vec3> roots_;
};

void CellPlacer::fail(const std::string& what, int tries, const Rejections& why,
                      const SourceLocation* where) const {
  std::string reasons;
  const auto add = [&](int n, const std::string& text) {
    if (n == 0) return;
    if (!reasons.empty()) reasons += ", ";
    reasons += std::to_string(n) + " " + text;
  };
  add(why.spacing, "closer than min_spacing to another root");
  add(why.itself, "touching itself");
  int worst_cell = -1, worst = 0;
  for (const auto& [c, n] : why.by_cell) {
    const CellSpec& other = scene_.cells[static_cast<std::size_t>(c)];
    const auto fil = why.filopodia.find(c);
    const int nf = fil == why.filopodia.end() ? 0 : fil->second;
    const std::string owner =
        static_cast<std::size_t>(c) == index_ ? "its own cell" : cell_title(other);
    add(n - nf, "within contact distance of the body of " + owner);
    add(nf, "within contact distance of filopodia of " + owner);
    if (static_cast<std::size_t>(c) != index_ && n > worst) {
      worst = n;
      worst_cell = c;
    }
  }
  for (const auto& [o, count_and_gap] : why.obstacles) {
    std::ostringstream text;
    text.precision(3);
    text << "within contact distance of "
         << (o < static_cast<int>(scene_.obstacles.size()) ? "obstacle " + std::to_string(o + 1)
                                                           : std::string("the walls"))
         << " (gap down to " << count_and_gap.second << " µm)";
    add(count_and_gap.first, text.str());
  }
  std::vector<Diagnostic> d;
  d.push_back(
      {where && !(where->file.empty() && where->key_path.empty()) ? *where : cell_location(cell_),
       cell_title(cell_) + ": " + what + " cannot be placed: " +
           (tries == 1 ? std::string("its only placement")
                       : "each of " + std::to_string(tries) + " placements") +
           " was rejected (" + reasons +
           "); fewer, shorter or more widely spaced filopodia, or cells further apart, would fit"});
  if (worst_cell >= 0) {
    const CellSpec& other = scene_.cells[static_cast<std::size_t>(worst_cell)];
    d.push_back({cell_location(other),
                 cell_title(other) + " is in the way of the filopodia of " + cell_title(cell_)});
  }
  throw InputError(d);
}

}  // namespace

std::vector<FilopodiumGeometry> place_filopodia(const Scene& scene, std::size_t cell_index,
                                                const CellGeometry& body, ClearanceWorld& world,
                                                int first_label) {
  if (!scene.effects.filopodia) return {};
  return CellPlacer(scene, cell_index, body, world).place(first_label);
}

}  // namespace filosim
