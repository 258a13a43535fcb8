// [texture] and [microscope] (PSF, illumination, camera).
#include <cmath>

#include "scene/internal/checks.h"
#include "scene/internal/sections.h"

namespace filosim::scene_internal {
namespace {

void warn_if_off(TableReader& t, std::string_view key, bool effect_on, std::string_view effect) {
  if (t.has(key) && !effect_on) {
    t.warning(key, "is set but " + std::string(effect) + " is off");
  }
}

void read_psf(TableReader& m, Scene& scene, const std::filesystem::path& base_dir) {
  TableReader t = m.table("psf");
  PsfSpec& p = scene.microscope.psf;
  if (t.present() && !scene.effects.optics.blur) t.warning("", "is set but blur is off");
  if (const auto model = t.choice("model", {"gaussian", "born-wolf", "file"})) {
    p.model = *model == "born-wolf" ? PsfModel::born_wolf
              : *model == "file"    ? PsfModel::file
                                    : PsfModel::gaussian;
  }
  const bool file = p.model == PsfModel::file;
  p.file = resolve_file(t, "file", base_dir, file && scene.effects.optics.blur);
  if (const auto v = t.vector("voxel_size", Dimension::length, file && scene.effects.optics.blur)) {
    if (!(v->minCoeff() > 0.0)) t.error("voxel_size", "must be > 0 in every component");
    p.voxel_size_um = *v;
  }
  if (!file && (t.has("file") || t.has("voxel_size"))) {
    t.error(t.has("file") ? "file" : "voxel_size", "applies only to psf.model = \"file\"");
  }
  p.numerical_aperture = positive_quantity(t, "numerical_aperture", Dimension::dimensionless, 1.2);
  p.emission_wavelength_um = positive_quantity(t, "emission_wavelength", Dimension::length, 0.51);
  p.excitation_wavelength_um =
      positive_quantity(t, "excitation_wavelength", Dimension::length, 0.488);
  p.immersion_index = bounded_number(t, "immersion_index", 1.33, 1.0, 3.0);
  if (!(p.numerical_aperture < p.immersion_index)) {
    t.error("numerical_aperture",
            "must be below the immersion index (" + format_double(p.immersion_index) + ")");
  }
  p.confocal = t.boolean_or("confocal", true);
  p.pinhole_airy_units = positive_quantity(t, "pinhole", Dimension::dimensionless, 1.0);
  t.finish();
}

void read_camera(TableReader& m, Scene& scene) {
  TableReader t = m.table("camera");
  CameraSpec& c = scene.microscope.camera;
  const OpticsEffects& o = scene.effects.optics;
  c.photons_per_particle =
      positive_quantity(t, "photons_per_particle", Dimension::dimensionless, 2.0, true);
  c.quantum_efficiency = bounded_number(t, "quantum_efficiency", 0.8, 0.0, 1.0, /*open_lo=*/true);
  c.background = positive_quantity(t, "background", Dimension::dimensionless, 2.0, true);
  warn_if_off(t, "background", o.background, "background");
  c.dark_current = positive_quantity(t, "dark_current", Dimension::dimensionless, 0.06, true);
  warn_if_off(t, "dark_current", o.dark_current, "dark-current");
  c.readout_noise = positive_quantity(t, "readout_noise", Dimension::dimensionless, 1.5, true);
  warn_if_off(t, "readout_noise", o.readout_noise, "readout-noise");
  c.gain = positive_quantity(t, "gain", Dimension::dimensionless, 1.0);
  c.offset = positive_quantity(t, "offset", Dimension::dimensionless, 100.0, true);
  if (const auto bits = t.integer("bit_depth")) {
    if (*bits != 8 && *bits != 12 && *bits != 16) {
      t.error("bit_depth", "must be 8, 12 or 16, found " + std::to_string(*bits));
    } else {
      c.bit_depth = static_cast<int>(*bits);
    }
  }
  t.finish();
}

}  // namespace

void read_texture(TableReader& root, Scene& scene) {
  TableReader t = root.table("texture");
  if (t.present() && !scene.effects.texture) t.warning("", "is set but texture is off");
  TextureSpec& x = scene.texture;
  if (auto noise = t.choice("noise", {"perlin"})) x.noise = *noise;
  x.feature_size_um = positive_quantity(t, "feature_size", Dimension::length, 2.0);
  x.octaves = integer_at_least(t, "octaves", 4, 1);
  x.persistence = bounded_number(t, "persistence", 0.5, 0.0, 1.0, /*open_lo=*/true);
  x.contrast = bounded_number(t, "contrast", 0.5, 0.0, 1.0, false, /*open_hi=*/true);
  x.particles_per_um3 = positive_quantity(t, "particles_per_um3", Dimension::dimensionless, 1000.0);
  x.filopodium_brightness =
      positive_quantity(t, "filopodium_brightness", Dimension::dimensionless, 1.5, true);
  t.finish();
}

void read_microscope(TableReader& root, Scene& scene, const std::filesystem::path& base_dir) {
  TableReader t = root.table("microscope");
  MicroscopeSpec& m = scene.microscope;
  if (const auto v = t.vector("voxel_size", Dimension::length)) {
    if (!(v->minCoeff() > 0.0)) {
      t.error("voxel_size", "must be > 0 in every component");
    } else {
      m.has_voxel_size = true;
      m.voxel_size_um = *v;
    }
  }
  const auto size = t.int_vector("size");
  if (size && !(size->minCoeff() > 0)) t.error("size", "must be > 0 in every component");
  if (size) {
    m.size = *size;
  } else if (m.has_voxel_size) {
    const Vec3 extent = scene.info.domain_max_um - scene.info.domain_min_um;
    for (int i = 0; i < 3; ++i) {
      m.size[i] = std::max(1, static_cast<int>(std::lround(extent[i] / m.voxel_size_um[i])));
    }
  }
  if (const auto o = t.int_vector("oversampling")) {
    if (!(o->minCoeff() >= 1)) {
      t.error("oversampling", "must be >= 1 in every component");
    } else {
      m.oversampling = *o;
    }
  }
  read_psf(t, scene, base_dir);
  TableReader illumination = t.table("illumination");
  if (illumination.present() && !scene.effects.optics.illumination) {
    illumination.warning("", "is set but illumination is off");
  }
  if (auto model = illumination.choice("model", {"paraboloid"})) m.illumination_model = *model;
  m.illumination_falloff = bounded_number(illumination, "falloff", 0.3, 0.0, 1.0, false, true);
  illumination.finish();
  read_camera(t, scene);
  t.finish();
}

}  // namespace filosim::scene_internal
