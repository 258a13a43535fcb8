// [[cell]] with its body, [cell.filopodia], [[cell.filopodium]], [cell.trajectory]; and
// [[obstacle]].
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numbers>

#include "scene/internal/checks.h"
#include "scene/internal/sections.h"
#include "scene/suggest.h"

namespace filosim::scene_internal {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A direction as a unit vector. One that is unit already (as the resolved scene writes it) is
// kept bit for bit: normalising it again can move its last bit, and the resolved scene must load
// back to the very same Scene.
Vec3 unit(const Vec3& v) {
  return std::abs(v.squaredNorm() - 1.0) <= 4 * std::numeric_limits<double>::epsilon()
             ? v
             : Vec3(v.normalized());
}

RootKind read_root(TableReader& t, RootKind fallback) {
  const auto root = t.choice("root", {"clamped", "pinned"});
  if (!root) return fallback;
  return *root == "pinned" ? RootKind::pinned : RootKind::clamped;
}

TipForceSpec read_tip_force(TableReader& parent, const TipForceSpec& fallback) {
  TableReader t = parent.table("tip_force");
  if (!t.present()) return fallback;
  TipForceSpec f;
  f.present = true;
  f.magnitude_pn = positive_range(t, "magnitude", Dimension::force, Range{}, /*required=*/true,
                                  /*allow_zero=*/true);
  if (t.holds_string("direction")) {
    const auto d = t.choice("direction", {"lateral", "tangent", "random"});
    f.direction = !d || *d == "lateral" ? TipDirection::lateral
                  : *d == "tangent"     ? TipDirection::tangent
                                        : TipDirection::random;
  } else if (const auto v = t.vector("direction", Dimension::dimensionless)) {
    if (!(v->norm() > 0.0)) {
      t.error("direction", "a direction vector must not be zero");
    } else {
      f.direction = TipDirection::vector;
      f.direction_vector = unit(*v);
    }
  }
  if (const auto period = t.int_range("period")) {
    if (period->min < 1) {
      t.error("period", "must be >= 1 frame, found " + std::to_string(period->min));
    } else {
      f.periodic = true;
      f.period_frames = *period;
    }
  }
  t.finish();
  return f;
}

// Meshing cost grows as (size / mesh_size)³ and the mesher cannot be stopped half-way: a mesh
// size that would give more than a million tetrahedra is said before meshing starts, with the
// estimate. The mesher's tetrahedra have mean edge ≈ mesh_size, and a fine mesh holds 1.05
// regular tetrahedra's worth per volume (a 2.5 µm ball: 4713 tetrahedra at 0.5 µm, 21391 at
// 0.3 µm, against 4442 and 20566 regular ones).
constexpr double kLargeMeshTets = 1e6;

void warn_about_mesh_size(TableReader& t, const BodySpec& b) {
  const double volume = 4.0 / 3.0 * std::numbers::pi * b.radii_um.prod();
  const double regular_tet = std::pow(b.mesh_size_um, 3) / (6.0 * std::numbers::sqrt2);
  const double tets = 1.05 * volume / regular_tet;
  if (tets > kLargeMeshTets) {
    char count[32];
    std::snprintf(count, sizeof(count), "%.2g", tets);
    t.warning("mesh_size", "gives about " + std::string(count) +
                               " tetrahedra (more than 10^6): meshing takes minutes and every "
                               "step solves for all their nodes; doubling mesh_size gives 8 "
                               "times fewer");
  }
}

BodySpec read_body(TableReader& cell, const std::filesystem::path& base_dir) {
  TableReader t = cell.table("body");
  BodySpec b;
  if (!t.present()) {
    cell.error("body", "required key is missing (the cell body: shape, center, radii)");
    return b;
  }
  if (const auto shape = t.choice("shape", {"ellipsoid", "sphere", "mesh"})) {
    b.shape = *shape == "sphere" ? BodyShape::sphere
              : *shape == "mesh" ? BodyShape::mesh
                                 : BodyShape::ellipsoid;
  }
  b.center_um = t.vector("center", Dimension::length, true).value_or(Vec3::Zero());
  const auto radii = t.vector("radii", Dimension::length);
  const auto radius = t.quantity("radius", Dimension::length);
  const bool analytic = b.shape != BodyShape::mesh;
  if (radii && radius) {
    t.error("radius", "give either body.radii or body.radius, not both");
  } else if (analytic && !radii && !radius && !t.failed("radii") && !t.failed("radius")) {
    t.error("radii",
            "required key is missing (semi-axes such as [\"7 um\", \"5.5 um\", \"4 um\"], "
            "or body.radius)");
  } else if (!analytic && (radii || radius)) {
    t.error(radii ? "radii" : "radius", "does not apply to shape = \"mesh\"");
  }
  if (analytic) {
    b.radii_um = radii.value_or(Vec3::Constant(radius.value_or(0.0)));
    if ((radii || radius) && !(b.radii_um.minCoeff() > 0.0)) {
      t.error(radii ? "radii" : "radius", "semi-axes must be > 0");
    }
    if (b.shape == BodyShape::sphere && radii && b.radii_um.maxCoeff() != b.radii_um.minCoeff()) {
      t.error("radii", "a sphere's semi-axes must be equal (use shape = \"ellipsoid\")");
    }
  }
  b.orientation_rad = t.vector("orientation", Dimension::angle).value_or(Vec3::Zero());
  TableReader rough = t.table("roughness");
  b.roughness_amplitude_um =
      positive_quantity(rough, "amplitude", Dimension::length, 0.0, /*allow_zero=*/true);
  b.roughness_scale_um = positive_quantity(rough, "scale", Dimension::length, 3.0);
  rough.finish();
  b.mesh_size_um = positive_quantity(t, "mesh_size", Dimension::length, 1.0);
  b.file = resolve_file(t, "file", base_dir, b.shape == BodyShape::mesh);
  if (b.shape != BodyShape::mesh && t.has("file")) {
    t.error("file", "applies only to shape = \"mesh\"");
  }
  if (analytic && b.roughness_amplitude_um >= b.radii_um.minCoeff() && b.radii_um.minCoeff() > 0) {
    rough.error("amplitude", "must be smaller than the smallest semi-axis");
  }
  if (analytic && !t.failed("") && b.radii_um.minCoeff() > 0) warn_about_mesh_size(t, b);
  t.finish();
  return b;
}

FilopodiaSpec read_filopodia(TableReader& cell) {
  TableReader t = cell.table("filopodia");
  FilopodiaSpec f;
  f.count = integer_at_least(t, "count", 0, 0);
  const bool needed = f.count > 0;
  f.material = t.string("material", needed).value_or("");
  f.length_um = positive_range(t, "length", Dimension::length, Range{}, needed);
  f.radius_um = positive_range(t, "radius", Dimension::length, Range{}, needed);
  f.segment_length_um = positive_quantity(t, "segment_length", Dimension::length, 0.25);
  f.bend_rad = positive_range(t, "bend", Dimension::angle, Range{}, false, /*allow_zero=*/true);
  f.spread_rad = positive_quantity(t, "spread", Dimension::angle, 20.0 * kDeg, true);
  if (f.spread_rad >= 90.0 * kDeg) t.error("spread", "must be below 90 deg");
  f.min_spacing_um = positive_quantity(t, "min_spacing", Dimension::length, 1.0, true);
  f.root = read_root(t, RootKind::clamped);
  f.tip_force = read_tip_force(t, TipForceSpec{});
  t.finish();
  return f;
}

std::vector<ExplicitFilopodiumSpec> read_explicit_filopodia(TableReader& cell,
                                                            const FilopodiaSpec& generated) {
  std::vector<ExplicitFilopodiumSpec> out;
  for (TableReader& t : cell.table_array("filopodium")) {
    ExplicitFilopodiumSpec f;
    f.where = t.location();
    if (const auto d = t.vector("direction", Dimension::dimensionless, true)) {
      if (!(d->norm() > 0.0)) {
        t.error("direction", "must not be zero");
      } else {
        f.direction = unit(*d);
      }
    }
    f.length_um = required_positive_quantity(t, "length", Dimension::length);
    f.radius_um = required_positive_quantity(t, "radius", Dimension::length);
    f.bend_rad = positive_quantity(t, "bend", Dimension::angle, 0.0, true);
    f.segment_length_um =
        positive_quantity(t, "segment_length", Dimension::length, generated.segment_length_um);
    f.root = read_root(t, generated.root);
    f.material = t.string("material").value_or(generated.material);
    if (f.material.empty()) {
      t.error("material", "required key is missing (no filopodia.material to inherit)");
    }
    // Each explicit filopodium states its own tip force (none when absent).
    f.tip_force = read_tip_force(t, TipForceSpec{});
    t.finish();
    out.push_back(f);
  }
  return out;
}

// The core starts at body.center at frame 0 and moves linearly between waypoints; every
// stretch must keep the shift per step within max_shift_per_step.
void check_shifts(TableReader& t, const TrajectorySpec& tr, const BodySpec& body,
                  int steps_per_frame) {
  if (steps_per_frame < 1) return;
  Waypoint previous{0, body.center_um};
  for (std::size_t i = 0; i < tr.waypoints.size(); ++i) {
    const Waypoint& w = tr.waypoints[i];
    const double distance = (w.position_um - previous.position_um).norm();
    const std::string which = "waypoints[" + std::to_string(i + 1) + "]";
    if (w.frame == previous.frame) {
      if (distance > 0.0) {
        t.error("waypoints", which + " at frame 0 must be at body.center (the core starts there)");
      }
    } else {
      const double per_step = distance / ((w.frame - previous.frame) * double(steps_per_frame));
      if (per_step > tr.max_shift_per_step_um * (1.0 + 1e-12)) {
        t.error("waypoints", which + " needs a shift of " +
                                 format_rounded(per_step, Dimension::length) +
                                 " per step from frame " + std::to_string(previous.frame) +
                                 ", above max_shift_per_step = " +
                                 format_quantity(tr.max_shift_per_step_um, Dimension::length));
      }
    }
    previous = w;
  }
}

// Waypoints a run never reaches, or that take the centre out of the domain: legal (a cell may
// leave the field of view on purpose), but worth a word.
void warn_about_waypoints(TableReader& t, const TrajectorySpec& tr, const SceneInfo& info,
                          bool domain_known) {
  const int last = info.frames - 1;
  for (std::size_t i = 0; i < tr.waypoints.size(); ++i) {
    const Waypoint& w = tr.waypoints[i];
    const std::string which = "waypoints[" + std::to_string(i + 1) + "]";
    if (info.frames > 0 && w.frame > last) {
      t.warning("waypoints", which + " is at frame " + std::to_string(w.frame) +
                                 ", after the last frame (" + std::to_string(last) +
                                 "): the run ends before the core gets there");
      break;  // the later ones are later still
    }
    const bool inside = (w.position_um.array() >= info.domain_min_um.array()).all() &&
                        (w.position_um.array() <= info.domain_max_um.array()).all();
    if (domain_known && !inside) {
      std::string at;
      for (int k = 0; k < 3; ++k) {
        at += (k ? ", " : "") + format_rounded(w.position_um[k], Dimension::length);
      }
      t.warning("waypoints", which + " at [" + at +
                                 "] is outside the domain: the cell's centre leaves the imaged "
                                 "volume" +
                                 (info.walls ? ", and the walls hold its body back" : ""));
    }
  }
}

TrajectorySpec read_trajectory(TableReader& cell, const BodySpec& body, bool mechanics,
                               const SceneInfo& info, bool domain_known) {
  const int steps_per_frame = info.steps_per_frame;
  TableReader t = cell.table("trajectory");
  TrajectorySpec tr;
  if (!t.present() && mechanics) {
    cell.error("trajectory", "required key is missing (the core's waypoints) with mechanics on");
  }
  if (t.present() && !mechanics) t.warning("", "is set but mechanics is off");
  for (TableReader& w : t.table_array("waypoints")) {
    Waypoint p;
    p.frame = integer_at_least(w, "frame", 0, 0, true);
    p.position_um = w.vector("position", Dimension::length, true).value_or(Vec3::Zero());
    w.finish();
    if (!tr.waypoints.empty() && p.frame <= tr.waypoints.back().frame) {
      t.error("waypoints", "waypoint frames must increase (frame " + std::to_string(p.frame) +
                               " after frame " + std::to_string(tr.waypoints.back().frame) + ")");
    }
    tr.waypoints.push_back(p);
  }
  if (t.present() && mechanics && tr.waypoints.empty()) {
    t.error("waypoints", "required key is missing (e.g. [{ frame = 70, position = [...] }])");
  }
  tr.max_shift_per_step_um = positive_quantity(t, "max_shift_per_step", Dimension::length, 0.03);
  tr.core_radius_um =
      positive_quantity(t, "core_radius", Dimension::length, default_core_radius(body));
  // A core that reaches past every surface point takes in every node: nothing is left to
  // deform (the mechanics checks the same for mesh bodies once they are built).
  const double reach = body.radii_um.maxCoeff() + body.roughness_amplitude_um;
  if (body.shape != BodyShape::mesh && t.has("core_radius") && tr.core_radius_um >= reach) {
    t.error("core_radius", "the core (" + format_quantity(tr.core_radius_um, Dimension::length) +
                               ") takes in the whole body (largest semi-axis plus roughness " +
                               format_quantity(reach, Dimension::length) +
                               "): the driven core must leave free nodes around it to deform");
  }
  // Shifts are measured from body.center: not when the body already failed.
  if (mechanics && !cell.failed("body")) check_shifts(t, tr, body, steps_per_frame);
  if (mechanics) warn_about_waypoints(t, tr, info, domain_known);
  t.finish();
  return tr;
}

void check_material(TableReader& t, std::string_view key, const std::string& name,
                    const Scene& scene) {
  if (name.empty() || scene.materials.count(name) > 0) return;
  std::vector<std::string> known;
  for (const auto& entry : scene.materials) known.push_back(entry.first);
  std::string message = "no material named \"" + name + "\" ([materials." + name + "] is missing)";
  const std::string near = nearest(name, known);
  if (!near.empty()) message += "; did you mean \"" + near + "\"?";
  t.error(key, message);
}

// The initial centre must lie in the domain; with walls, the whole (analytic) body too.
void check_inside_domain(TableReader& t, const BodySpec& body, const SceneInfo& info) {
  if (!t.has("body") || t.failed("body")) return;
  TableReader b = t.table("body");
  if (!b.has("center")) return;
  const bool inside = (body.center_um.array() >= info.domain_min_um.array()).all() &&
                      (body.center_um.array() <= info.domain_max_um.array()).all();
  if (!inside) {
    b.error("center", "the cell's centre is outside the domain");
    return;
  }
  if (info.walls && body.shape != BodyShape::mesh) {
    const double reach = body.radii_um.maxCoeff() + body.roughness_amplitude_um;
    if (((body.center_um.array() - reach) < info.domain_min_um.array()).any() ||
        ((body.center_um.array() + reach) > info.domain_max_um.array()).any()) {
      b.error("center", "with scene.walls the body must lie inside the domain");
    }
  }
}

}  // namespace

std::string resolve_file(TableReader& t, std::string_view key,
                         const std::filesystem::path& base_dir, bool required) {
  const auto name = t.string(key, required);
  if (!name) return {};
  std::filesystem::path p(*name);
  if (p.is_relative()) p = base_dir / p;
  p = p.lexically_normal();
  if (!std::filesystem::is_regular_file(p)) {
    t.error(key, "no such file: " + p.string());
  }
  return p.string();
}

void read_cells(TableReader& root, Scene& scene, const std::filesystem::path& base_dir) {
  int label = 0;
  for (TableReader& t : root.table_array("cell")) {
    CellSpec c;
    c.label = ++label;
    c.where = t.location();
    c.name = t.string("name").value_or("cell-" + std::to_string(c.label));
    for (const CellSpec& other : scene.cells) {
      if (other.name == c.name) {
        t.error("name", "cell name \"" + c.name + "\" is already used by cell[" +
                            std::to_string(other.label) + "]");
      }
    }
    c.material = t.string("material", true).value_or("");
    check_material(t, "material", c.material, scene);
    c.body = read_body(t, base_dir);
    // A domain that failed (or a missing [scene]) has no bounds to check the centre against.
    const bool domain_known = !root.failed("scene", false) && !root.failed("scene.domain");
    if (domain_known) check_inside_domain(t, c.body, scene.info);
    c.filopodia = read_filopodia(t);
    c.explicit_filopodia = read_explicit_filopodia(t, c.filopodia);
    if (c.filopodia.count > 0) {
      TableReader f = t.table("filopodia");
      check_material(f, "material", c.filopodia.material, scene);
    }
    for (std::size_t i = 0; i < c.explicit_filopodia.size(); ++i) {
      TableReader f = t.table_array("filopodium")[i];
      check_material(f, f.has("material") ? "material" : "", c.explicit_filopodia[i].material,
                     scene);
    }
    if (!scene.effects.filopodia && (t.has("filopodia") || t.has("filopodium"))) {
      t.warning(t.has("filopodia") ? "filopodia" : "filopodium",
                "is set but effects.filopodia is off");
    }
    c.trajectory = read_trajectory(t, c.body, scene.effects.mechanics, scene.info, domain_known);
    t.finish();
    scene.cells.push_back(std::move(c));
  }
}

void read_obstacles(TableReader& root, Scene& scene, const std::filesystem::path& base_dir) {
  for (TableReader& t : root.table_array("obstacle")) {
    ObstacleSpec o;
    o.where = t.location();
    const auto shape = t.choice("shape", {"plane", "box", "sphere", "mesh", "bullet"});
    if (!t.has("shape"))
      t.error("shape", "required key is missing (plane, box, sphere, mesh, bullet)");
    const std::string kind = shape.value_or("");
    o.shape = kind == "box"      ? ObstacleShape::box
              : kind == "sphere" ? ObstacleShape::sphere
              : kind == "mesh"   ? ObstacleShape::mesh
              : kind == "bullet" ? ObstacleShape::bullet
                                 : ObstacleShape::plane;
    // Every key is read (so every key is known); then each must match the shape.
    const bool plane = kind == "plane", box = kind == "box", sphere = kind == "sphere";
    const bool file = kind == "mesh" || kind == "bullet";
    const auto applies = [&](std::string_view key, bool ok) {
      if (t.has(key) && !ok && shape) {
        t.error(key, "does not apply to shape = \"" + kind + "\"");
      }
    };
    o.point_um = t.vector("point", Dimension::length, plane).value_or(Vec3::Zero());
    applies("point", plane);
    if (const auto n = t.vector("normal", Dimension::dimensionless, plane)) {
      if (!(n->norm() > 0.0)) {
        t.error("normal", "must not be zero");
      } else {
        o.normal = unit(*n);
      }
    }
    applies("normal", plane);
    o.center_um = t.vector("center", Dimension::length, box || sphere).value_or(Vec3::Zero());
    applies("center", box || sphere);
    o.half_extents_um = t.vector("half_extents", Dimension::length, box).value_or(Vec3::Zero());
    applies("half_extents", box);
    if (box && t.has("half_extents") && !(o.half_extents_um.minCoeff() > 0.0)) {
      t.error("half_extents", "must be > 0 in every component");
    }
    o.radius_um = sphere ? required_positive_quantity(t, "radius", Dimension::length)
                         : t.quantity("radius", Dimension::length).value_or(0.0);
    applies("radius", sphere);
    o.file = resolve_file(t, "file", base_dir, file);
    applies("file", file);
    o.offset_um = t.vector("offset", Dimension::length).value_or(Vec3::Zero());
    applies("offset", file);
    t.finish();
    scene.obstacles.push_back(o);
  }
}

}  // namespace filosim::scene_internal
