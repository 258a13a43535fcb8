#include "scene/writer.h"

#include <toml++/toml.h>
#include <sstream>

#include "common/units.h"

namespace filosim {
namespace {

std::string q(double v, Dimension d) { return "\"" + format_quantity(v, d) + "\""; }
std::string num(double v) { return format_double(v); }
// A basic string (or quoted key) through toml++'s own escaping, so that any text the loader
// accepted (control characters, quotes, non-ASCII) reads back unchanged. Single-line and
// double-quoted only: the writer's output stays one line per key; UTF-8 is kept as it is.
std::string str(const std::string& s) {
  std::ostringstream out;
  out << toml::toml_formatter{toml::value<std::string>{s},
                              toml::format_flags::allow_unicode_strings};
  return out.str();
}
std::string boolean(bool b) { return b ? "true" : "false"; }
std::string vec(const Vec3& v, Dimension d) {
  if (d == Dimension::dimensionless) {
    return "[" + num(v[0]) + ", " + num(v[1]) + ", " + num(v[2]) + "]";
  }
  return "[" + q(v[0], d) + ", " + q(v[1], d) + ", " + q(v[2], d) + "]";
}
std::string ivec(const Vec3i& v) {
  return "[" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + ", " + std::to_string(v[2]) +
         "]";
}
std::string range(const Range& r, Dimension d) {
  if (r.is_fixed()) return q(r.min, d);
  return "[" + q(r.min, d) + ", " + q(r.max, d) + "]";
}
std::string root(RootKind k) { return k == RootKind::pinned ? "\"pinned\"" : "\"clamped\""; }

void tip_force(std::ostream& out, const std::string& table, const TipForceSpec& f) {
  if (!f.present) return;
  out << "\n[" << table << ".tip_force]\n";
  out << "magnitude = " << range(f.magnitude_pn, Dimension::force) << "\n";
  switch (f.direction) {
    case TipDirection::lateral: out << "direction = \"lateral\"\n"; break;
    case TipDirection::tangent: out << "direction = \"tangent\"\n"; break;
    case TipDirection::random: out << "direction = \"random\"\n"; break;
    case TipDirection::vector:
      out << "direction = " << vec(f.direction_vector, Dimension::dimensionless) << "\n";
      break;
  }
  if (f.periodic) {
    out << "period = [" << f.period_frames.min << ", " << f.period_frames.max << "]\n";
  }
}

void effects(std::ostream& out, const Effects& e) {
  out << "\n[effects]\nmechanics = " << boolean(e.mechanics)
      << "\nfilopodia = " << boolean(e.filopodia) << "\ncollisions = [";
  std::string sep;
  const auto item = [&](bool on, const char* name) {
    if (on) {
      out << sep << "\"" << name << "\"";
      sep = ", ";
    }
  };
  item(e.collisions.body_body, "body-body");
  item(e.collisions.body_filopodium, "body-filopodium");
  item(e.collisions.filopodium_filopodium, "filopodium-filopodium");
  item(e.collisions.self, "self");
  item(e.collisions.obstacle, "obstacle");
  out << "]\ntip_forces = " << boolean(e.tip_forces) << "\ntexture = " << boolean(e.texture)
      << "\noptics = [";
  sep.clear();
  item(e.optics.blur, "blur");
  item(e.optics.illumination, "illumination");
  item(e.optics.shot_noise, "shot-noise");
  item(e.optics.dark_current, "dark-current");
  item(e.optics.readout_noise, "readout-noise");
  item(e.optics.background, "background");
  out << "]\n";
}

void cell(std::ostream& out, const CellSpec& c, bool mechanics) {
  const BodySpec& b = c.body;
  out << "\n[[cell]]\nname = " << str(c.name) << "\nmaterial = " << str(c.material) << "\n";
  out << "\n[cell.body]\nshape = "
      << (b.shape == BodyShape::sphere ? "\"sphere\""
          : b.shape == BodyShape::mesh ? "\"mesh\""
                                       : "\"ellipsoid\"")
      << "\ncenter = " << vec(b.center_um, Dimension::length) << "\n";
  if (b.shape == BodyShape::mesh) {
    out << "file = " << str(b.file) << "\n";
  } else {
    out << "radii = " << vec(b.radii_um, Dimension::length) << "\n";
  }
  out << "orientation = " << vec(b.orientation_rad, Dimension::angle)
      << "\nmesh_size = " << q(b.mesh_size_um, Dimension::length)
      << "\nroughness = { amplitude = " << q(b.roughness_amplitude_um, Dimension::length)
      << ", scale = " << q(b.roughness_scale_um, Dimension::length) << " }\n";
  const FilopodiaSpec& f = c.filopodia;
  out << "\n[cell.filopodia]\ncount = " << f.count << "\n";
  if (!f.material.empty()) out << "material = " << str(f.material) << "\n";
  // Required with count > 0, optional (and unused) with none: written when given.
  if (f.length_um != Range{}) out << "length = " << range(f.length_um, Dimension::length) << "\n";
  if (f.radius_um != Range{}) out << "radius = " << range(f.radius_um, Dimension::length) << "\n";
  out << "segment_length = " << q(f.segment_length_um, Dimension::length)
      << "\nbend = " << range(f.bend_rad, Dimension::angle)
      << "\nspread = " << q(f.spread_rad, Dimension::angle)
      << "\nmin_spacing = " << q(f.min_spacing_um, Dimension::length) << "\nroot = " << root(f.root)
      << "\n";
  tip_force(out, "cell.filopodia", f.tip_force);
  for (const auto& e : c.explicit_filopodia) {
    out << "\n[[cell.filopodium]]\ndirection = " << vec(e.direction, Dimension::dimensionless)
        << "\nlength = " << q(e.length_um, Dimension::length)
        << "\nradius = " << q(e.radius_um, Dimension::length)
        << "\nbend = " << q(e.bend_rad, Dimension::angle)
        << "\nsegment_length = " << q(e.segment_length_um, Dimension::length)
        << "\nroot = " << root(e.root) << "\nmaterial = " << str(e.material) << "\n";
    tip_force(out, "cell.filopodium", e.tip_force);
  }
  const TrajectorySpec& t = c.trajectory;
  // Without mechanics the trajectory is optional and unused; it is written when the scene gave
  // any of it, so that it loads back the same.
  const TrajectorySpec unset{{}, TrajectorySpec{}.max_shift_per_step_um, default_core_radius(b)};
  if (!mechanics && t == unset) return;
  out << "\n[cell.trajectory]\n";
  if (!t.waypoints.empty()) {  // an empty array would not read as an array of tables
    out << "waypoints = [\n";
    for (const auto& w : t.waypoints) {
      out << "  { frame = " << w.frame << ", position = " << vec(w.position_um, Dimension::length)
          << " },\n";
    }
    out << "]\n";
  }
  out << "max_shift_per_step = " << q(t.max_shift_per_step_um, Dimension::length) << "\n";
  if (t.core_radius_um > 0.0)
    out << "core_radius = " << q(t.core_radius_um, Dimension::length) << "\n";
}

void obstacle(std::ostream& out, const ObstacleSpec& o) {
  out << "\n[[obstacle]]\n";
  switch (o.shape) {
    case ObstacleShape::plane:
      out << "shape = \"plane\"\npoint = " << vec(o.point_um, Dimension::length)
          << "\nnormal = " << vec(o.normal, Dimension::dimensionless) << "\n";
      break;
    case ObstacleShape::box:
      out << "shape = \"box\"\ncenter = " << vec(o.center_um, Dimension::length)
          << "\nhalf_extents = " << vec(o.half_extents_um, Dimension::length) << "\n";
      break;
    case ObstacleShape::sphere:
      out << "shape = \"sphere\"\ncenter = " << vec(o.center_um, Dimension::length)
          << "\nradius = " << q(o.radius_um, Dimension::length) << "\n";
      break;
    case ObstacleShape::mesh:
    case ObstacleShape::bullet:
      out << "shape = " << (o.shape == ObstacleShape::mesh ? "\"mesh\"" : "\"bullet\"")
          << "\nfile = " << str(o.file) << "\noffset = " << vec(o.offset_um, Dimension::length)
          << "\n";
      break;
  }
}

void microscope(std::ostream& out, const Scene& s) {
  const MicroscopeSpec& m = s.microscope;
  out << "\n[microscope]\n";
  if (m.has_voxel_size) out << "voxel_size = " << vec(m.voxel_size_um, Dimension::length) << "\n";
  // Resolved from the voxel size, or as given: a size without a voxel size is kept too.
  if (m.size != Vec3i::Zero()) out << "size = " << ivec(m.size) << "\n";
  out << "oversampling = " << ivec(m.oversampling) << "\n";
  const PsfSpec& p = m.psf;
  out << "\n[microscope.psf]\nmodel = "
      << (p.model == PsfModel::born_wolf ? "\"born-wolf\""
          : p.model == PsfModel::file    ? "\"file\""
                                         : "\"gaussian\"")
      << "\n";
  // With blur off both are optional, each on its own: a voxel size the scene left out stays out
  // (zero would not load back).
  if (p.model == PsfModel::file && !p.file.empty()) out << "file = " << str(p.file) << "\n";
  if (p.model == PsfModel::file && p.voxel_size_um != Vec3::Zero()) {
    out << "voxel_size = " << vec(p.voxel_size_um, Dimension::length) << "\n";
  }
  out << "numerical_aperture = " << num(p.numerical_aperture)
      << "\nemission_wavelength = " << q(p.emission_wavelength_um, Dimension::length)
      << "\nexcitation_wavelength = " << q(p.excitation_wavelength_um, Dimension::length)
      << "\nimmersion_index = " << num(p.immersion_index) << "\nconfocal = " << boolean(p.confocal)
      << "\npinhole = " << num(p.pinhole_airy_units) << "\n";
  out << "\n[microscope.illumination]\nmodel = " << str(m.illumination_model)
      << "\nfalloff = " << num(m.illumination_falloff) << "\n";
  const CameraSpec& c = m.camera;
  out << "\n[microscope.camera]\nphotons_per_particle = " << num(c.photons_per_particle)
      << "\nquantum_efficiency = " << num(c.quantum_efficiency)
      << "\nbackground = " << num(c.background) << "\ndark_current = " << num(c.dark_current)
      << "\nreadout_noise = " << num(c.readout_noise) << "\ngain = " << num(c.gain)
      << "\noffset = " << num(c.offset) << "\nbit_depth = " << c.bit_depth << "\n";
}

}  // namespace

std::string write_resolved_scene(const Scene& s) {
  std::ostringstream out;
  const SceneInfo& i = s.info;
  out << "# Resolved scene: every default filled in, every quantity in internal units\n"
         "# (um, s, pN, Pa, mg, rad). Loading this file gives the same scene.\n";
  out << "format = 1\n\n[scene]\nname = " << str(i.name) << "\nseed = " << i.seed
      << "\nframes = " << i.frames
      << "\nframe_interval = " << q(i.frame_interval_s, Dimension::time) << "\n";
  if (i.steps_per_frame > 0) out << "steps_per_frame = " << i.steps_per_frame << "\n";
  out << "time_step = " << q(i.time_step_s, Dimension::time)
      << "\ndomain = { min = " << vec(i.domain_min_um, Dimension::length)
      << ", max = " << vec(i.domain_max_um, Dimension::length) << " }\nwalls = " << boolean(i.walls)
      << "\n";
  effects(out, s.effects);
  const SolverSettings& v = s.solver;
  out << "\n[solver]\nengine = \"" << (v.engine == Engine::rigid ? "rigid" : "fem")
      << "\"\ntolerance = " << num(v.tolerance) << "\nmax_iterations = " << v.max_iterations
      << "\nwarm_start = " << boolean(v.warm_start)
      << "\nalarm_distance = " << q(v.alarm_distance_um, Dimension::length)
      << "\ncontact_distance = " << q(v.contact_distance_um, Dimension::length)
      << "\ndefer_margin = " << q(v.defer_margin_um, Dimension::length) << "\ncompliance = \""
      << (v.compliance == ComplianceMode::exact ? "exact" : "warped")
      << "\"\nfree_motion_tolerance = " << num(v.free_motion_tolerance)
      << "\nthreads = " << v.threads << "\nmin_mass_ratio = " << num(v.min_mass_ratio)
      << "\nmin_damping_ratio = " << num(v.min_damping_ratio)
      << "\nfilopodium_min_damping_ratio = " << num(v.filopodium_min_damping_ratio)
      << "\nmax_step_motion = " << q(v.max_step_motion_um, Dimension::length)
      << "\nmax_contact_force = " << q(v.max_contact_force_pn, Dimension::force)
      << "\non_infeasible = \"" << (v.on_infeasible == InfeasiblePolicy::stop ? "stop" : "continue")
      << "\"\n";
  out << "\n[medium]\nviscosity = " << q(s.medium.viscosity_pa_s, Dimension::viscosity) << "\n";
  for (const auto& [name, m] : s.materials) {
    out << "\n[materials." << str(name) << "]\nyoung = " << q(m.young_pa, Dimension::pressure)
        << "\npoisson = " << num(m.poisson)
        << "\ndensity = " << q(m.density_mg_per_um3, Dimension::density)
        << "\nrayleigh_mass = " << q(m.rayleigh_mass_per_s, Dimension::rate)
        << "\nrayleigh_stiffness = " << q(m.rayleigh_stiffness_s, Dimension::time) << "\n";
  }
  for (const auto& c : s.cells) cell(out, c, s.effects.mechanics);
  for (const auto& o : s.obstacles) obstacle(out, o);
  const TextureSpec& t = s.texture;
  out << "\n[texture]\nnoise = " << str(t.noise)
      << "\nfeature_size = " << q(t.feature_size_um, Dimension::length)
      << "\noctaves = " << t.octaves << "\npersistence = " << num(t.persistence)
      << "\ncontrast = " << num(t.contrast) << "\nparticles_per_um3 = " << num(t.particles_per_um3)
      << "\nfilopodium_brightness = " << num(t.filopodium_brightness) << "\n";
  microscope(out, s);
  const OutputSpec& o = s.output;
  out << "\n[output]\nimages = " << boolean(o.images) << "\nlabels = " << boolean(o.labels)
      << "\nmeshes = " << boolean(o.meshes) << "\npreviews = " << boolean(o.previews)
      << "\nphantom = " << boolean(o.phantom) << "\ncontacts = " << boolean(o.contacts)
      << "\nsequence = " << str(o.sequence) << "\n";
  return out.str();
}

}  // namespace filosim
