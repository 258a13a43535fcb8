// [scene], [effects], [solver], [medium], [materials.NAME] and [output].
#include <cctype>

#include "scene/internal/checks.h"
#include "scene/internal/sections.h"

namespace filosim::scene_internal {

void read_scene_info(TableReader& root, Scene& scene) {
  TableReader t = root.table("scene");
  if (!t.present()) {
    root.error("scene", "required table [scene] is missing");
    return;
  }
  SceneInfo& info = scene.info;
  if (auto name = t.string("name")) info.name = *name;
  if (auto seed = t.integer("seed", true)) {
    if (*seed < 0) {
      t.error("seed", "must be >= 0, found " + std::to_string(*seed));
    } else {
      info.seed = static_cast<std::uint64_t>(*seed);
    }
  }
  info.frames = integer_at_least(t, "frames", 0, 1, true);
  info.frame_interval_s = positive_quantity(t, "frame_interval", Dimension::time, 120.0);
  info.steps_per_frame = integer_at_least(t, "steps_per_frame", 0, 1, scene.effects.mechanics);
  if (!scene.effects.mechanics && t.has("steps_per_frame")) {
    t.warning("steps_per_frame", "is set but mechanics is off");
  }
  info.time_step_s = positive_quantity(t, "time_step", Dimension::time, 0.01);
  TableReader domain = t.table("domain");
  if (!domain.present())
    t.error("domain", "required key is missing ({ min = [...], max = [...] })");
  info.domain_min_um = domain.vector("min", Dimension::length, true).value_or(Vec3::Zero());
  info.domain_max_um = domain.vector("max", Dimension::length, true).value_or(Vec3::Zero());
  if (domain.present() && domain.has("min") && domain.has("max") &&
      !(info.domain_max_um.array() > info.domain_min_um.array()).all()) {
    domain.error("max", "must exceed domain.min in every component");
  }
  domain.finish();
  info.walls = t.boolean_or("walls", false);
  t.finish();
}

void read_effects(TableReader& root, Scene& scene) {
  TableReader t = root.table("effects");
  Effects& e = scene.effects;
  e.mechanics = t.boolean_or("mechanics", true);
  e.filopodia = t.boolean_or("filopodia", true);
  for (const auto& c : t.string_list("collisions", {"body-body", "body-filopodium",
                                                    "filopodium-filopodium", "self", "obstacle"})) {
    if (c == "body-body") e.collisions.body_body = true;
    if (c == "body-filopodium") e.collisions.body_filopodium = true;
    if (c == "filopodium-filopodium") e.collisions.filopodium_filopodium = true;
    if (c == "self") e.collisions.self = true;
    if (c == "obstacle") e.collisions.obstacle = true;
  }
  // When absent, cross_check() resolves it once the cells are read: true if any cell defines
  // tip forces.
  e.tip_forces = t.boolean("tip_forces").value_or(false);
  e.texture = t.boolean_or("texture", true);
  for (const auto& o : t.string_list("optics", {"blur", "illumination", "shot-noise",
                                                "dark-current", "readout-noise", "background"})) {
    if (o == "blur") e.optics.blur = true;
    if (o == "illumination") e.optics.illumination = true;
    if (o == "shot-noise") e.optics.shot_noise = true;
    if (o == "dark-current") e.optics.dark_current = true;
    if (o == "readout-noise") e.optics.readout_noise = true;
    if (o == "background") e.optics.background = true;
  }
  if (e.collisions.any() && !e.mechanics) {
    t.warning("collisions", "is set but mechanics is off: nothing moves, nothing collides");
  }
  t.finish();
}

void read_solver(TableReader& root, Scene& scene) {
  TableReader t = root.table("solver");
  SolverSettings& s = scene.solver;
  if (auto engine = t.choice("engine", {"fem", "rigid"})) {
    s.engine = *engine == "rigid" ? Engine::rigid : Engine::fem;
  }
  s.tolerance = positive_quantity(t, "tolerance", Dimension::dimensionless, 1e-6);
  s.max_iterations = integer_at_least(t, "max_iterations", 1000, 1);
  s.warm_start = t.boolean_or("warm_start", true);
  s.alarm_distance_um = positive_quantity(t, "alarm_distance", Dimension::length, 0.3);
  s.contact_distance_um = positive_quantity(t, "contact_distance", Dimension::length, 0.01);
  if (!(s.alarm_distance_um > s.contact_distance_um)) {
    t.error(t.has("alarm_distance") ? "alarm_distance" : "contact_distance",
            "alarm_distance (" + format_quantity(s.alarm_distance_um, Dimension::length) +
                ") must exceed contact_distance (" +
                format_quantity(s.contact_distance_um, Dimension::length) + ")");
  }
  if (t.has("alarm_distance") && !scene.effects.collisions.any()) {
    t.warning("alarm_distance", "is set but effects.collisions is empty");
  }
  s.defer_margin_um = positive_quantity(t, "defer_margin", Dimension::length, 0.05);
  if (t.has("defer_margin") && !scene.effects.collisions.any()) {
    t.warning("defer_margin", "is set but effects.collisions is empty");
  }
  if (auto mode = t.choice("compliance", {"exact", "warped"})) {
    s.compliance = *mode == "exact" ? ComplianceMode::exact : ComplianceMode::warped;
  }
  s.free_motion_tolerance =
      positive_quantity(t, "free_motion_tolerance", Dimension::dimensionless, 1e-5);
  if (!(s.free_motion_tolerance < 1.0)) {
    t.error("free_motion_tolerance", "must be below 1 (a relative error)");
  }
  s.threads = integer_at_least(t, "threads", 0, 0);
  s.min_mass_ratio =
      positive_quantity(t, "min_mass_ratio", Dimension::dimensionless, 0.01, /*allow_zero=*/true);
  s.min_damping_ratio = positive_quantity(t, "min_damping_ratio", Dimension::dimensionless, 2.0,
                                          /*allow_zero=*/true);
  s.filopodium_min_damping_ratio =
      positive_quantity(t, "filopodium_min_damping_ratio", Dimension::dimensionless, 2.0,
                        /*allow_zero=*/true);
  if (auto policy = t.choice("on_infeasible", {"continue", "stop"})) {
    s.on_infeasible = *policy == "stop" ? InfeasiblePolicy::stop : InfeasiblePolicy::continue_run;
  }
  s.max_step_motion_um = positive_quantity(t, "max_step_motion", Dimension::length, 2.0);
  s.max_contact_force_pn = positive_quantity(t, "max_contact_force", Dimension::force, 1e6);
  t.finish();
}

void read_medium(TableReader& root, Scene& scene) {
  TableReader t = root.table("medium");
  scene.medium.viscosity_pa_s =
      positive_quantity(t, "viscosity", Dimension::viscosity, 1e-3, /*allow_zero=*/true);
  if (t.has("viscosity") && !(scene.effects.mechanics && scene.effects.filopodia)) {
    t.warning("viscosity", "is set but there are no moving filopodia for it to act on");
  }
  t.finish();
}

void read_materials(TableReader& root, Scene& scene) {
  TableReader t = root.table("materials");
  for (auto& [name, m] : t.named_tables()) {
    Material material;
    material.name = name;
    material.young_pa = required_positive_quantity(m, "young", Dimension::pressure);
    if (const auto nu = m.number("poisson", true)) {
      if (!(*nu > -1.0 && *nu < 0.5)) {
        m.error("poisson", "must be in (-1, 0.5), found " + format_double(*nu));
      } else {
        material.poisson = *nu;
      }
    }
    material.density_mg_per_um3 = positive_quantity(m, "density", Dimension::density, 1e-9);
    material.rayleigh_mass_per_s =
        positive_quantity(m, "rayleigh_mass", Dimension::rate, 0.0, /*allow_zero=*/true);
    material.rayleigh_stiffness_s =
        positive_quantity(m, "rayleigh_stiffness", Dimension::time, 0.0, /*allow_zero=*/true);
    m.finish();
    scene.materials.emplace(name, material);
  }
  t.finish();
}

void read_output(TableReader& root, Scene& scene, bool* images_given) {
  TableReader t = root.table("output");
  OutputSpec& o = scene.output;
  const auto images = t.boolean("images");
  *images_given = images.has_value();
  o.images = images.value_or(scene.effects.texture);
  o.labels = t.boolean_or("labels", true);
  o.meshes = t.boolean_or("meshes", false);
  o.previews = t.boolean_or("previews", true);
  o.phantom = t.boolean_or("phantom", false);
  o.contacts = t.boolean_or("contacts", false);
  if (o.contacts && !scene.effects.collisions.any()) {
    t.warning("contacts", "is set but effects.collisions is empty: there are no contacts");
  }
  if (auto sequence = t.string("sequence")) {
    bool ok = !sequence->empty();
    for (char c : *sequence)
      ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-');
    if (ok) {
      o.sequence = *sequence;
    } else {
      t.error("sequence", "must be a folder name of letters, digits, '_' or '-', such as \"01\"");
    }
  }
  t.finish();
}

}  // namespace filosim::scene_internal
