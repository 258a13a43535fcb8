#include "random_scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <vector>

namespace filosim::test {
namespace {

// mt19937_64's sequence is fixed by the standard; the distributions of <random> are not, so the
// draws below are made from its raw output.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : engine_(seed) {}
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double real(double lo, double hi) { return lo + (hi - lo) * unit(); }
  /// Spread over decades, as tolerances and moduli are.
  double log_real(double lo, double hi) { return lo * std::pow(hi / lo, unit()); }
  int integer(int lo, int hi) { return lo + static_cast<int>(engine_() % (hi - lo + 1)); }
  std::uint64_t bits() { return engine_(); }
  bool chance(double p = 0.5) { return unit() < p; }
  template <typename T, std::size_t N>
  const T& pick(const std::array<T, N>& items) {
    return items[engine_() % N];
  }

 private:
  std::mt19937_64 engine_;
};

// The random names use these files (relative to the scene folder).
constexpr std::array<const char*, 3> kBodyFiles = {"cell.msh", "na\u00efve cell.vtu",
                                                   "two\nlines.msh"};
constexpr std::array<const char*, 3> kMeshObstacles = {"wall.obj", "gr\u00fcn.stl", "q\"uote.obj"};
constexpr std::array<const char*, 2> kBulletFiles = {"world.bullet", "back\\slash.bullet"};
constexpr std::array<const char*, 2> kPsfFiles = {"psf.tif", "\u03bc psf.tif"};

std::string utf8(char32_t c) {
  std::string out;
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
  return out;
}

std::string hex_escape(char32_t c) {
  char buffer[16];
  if (c < 0x10000) {
    std::snprintf(buffer, sizeof buffer, "\\u%04X", static_cast<unsigned>(c));
  } else {
    std::snprintf(buffer, sizeof buffer, "\\U%08X", static_cast<unsigned>(c));
  }
  return buffer;
}

/// One character of a TOML basic string, escaped in one of the ways TOML allows for it.
std::string toml_char(char32_t c, Draw& d) {
  switch (c) {
    case '"': return "\\\"";
    case '\\': return "\\\\";
    case '\n': return d.chance() ? "\\n" : hex_escape(c);
    case '\t': return d.chance() ? "\\t" : hex_escape(c);
    case '\b': return "\\b";
    case '\f': return "\\f";
    case '\r': return "\\r";
    default: break;
  }
  if (c < 0x20 || c == 0x7F) return hex_escape(c);
  if (c >= 0x80 && d.chance(0.3)) return hex_escape(c);
  return utf8(c);
}

std::string quoted(const std::string& utf8_text, Draw& d) {
  // The file names above are plain UTF-8: decoded here only as far as the escaping needs.
  std::string out = "\"";
  for (std::size_t i = 0; i < utf8_text.size();) {
    const auto b = static_cast<unsigned char>(utf8_text[i]);
    const std::size_t n = b < 0x80 ? 1 : b < 0xE0 ? 2 : b < 0xF0 ? 3 : 4;
    if (n == 1) {
      out += toml_char(b, d);
    } else {
      out += utf8_text.substr(i, n);
    }
    i += n;
  }
  return out + "\"";
}

/// A random name as TOML text: printable ASCII, every control character (NUL and DEL too),
/// quotes and backslashes, and two-, three- and four-byte UTF-8 characters. `suffix` keeps
/// names that must differ apart.
std::string random_name(Draw& d, const std::string& suffix) {
  constexpr std::array<char32_t, 14> kSpecial = {0x00, 0x0A, 0x09, 0x0D, 0x1B,   0x7F,   '"',
                                                 '\\', '\'', 0xE9, 0xB5, 0x4E2D, 0xFEFF, 0x1F600};
  std::string out = "\"";
  const int length = d.integer(0, 10);
  for (int i = 0; i < length; ++i) {
    const double kind = d.unit();
    char32_t c;
    if (kind < 0.4) {
      c = static_cast<char32_t>(d.integer(0x20, 0x7E));
    } else if (kind < 0.55) {
      c = static_cast<char32_t>(d.integer(0x00, 0x1F));
    } else if (kind < 0.75) {
      c = d.pick(kSpecial);
    } else if (kind < 0.9) {
      c = static_cast<char32_t>(d.integer(0x80, 0xD7FF));  // below the surrogates
    } else {
      c = static_cast<char32_t>(d.integer(0xE000, 0x10FFFF));
      if (c >= 0xFFFE && c <= 0xFFFF) c = 0xE000;
    }
    out += toml_char(c, d);
  }
  for (char c : suffix) out += toml_char(static_cast<unsigned char>(c), d);
  return out + "\"";
}

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

/// A quantity string in one of the units of its kind, holding the internal value `v`.
struct Unit {
  const char* symbol;
  double factor;
};
constexpr std::array<Unit, 4> kLength = {
    {{"um", 1.0}, {"nm", 1e-3}, {"\u00b5m", 1.0}, {"mm", 1e3}}};
constexpr std::array<Unit, 3> kTime = {{{"s", 1.0}, {"ms", 1e-3}, {"min", 60.0}}};
constexpr std::array<Unit, 2> kForce = {{{"pN", 1.0}, {"nN", 1e3}}};
constexpr std::array<Unit, 3> kPressure = {{{"Pa", 1.0}, {"kPa", 1e3}, {"MPa", 1e6}}};
constexpr std::array<Unit, 2> kAngle = {{{"rad", 1.0}, {"deg", 0.017453292519943295}}};

template <std::size_t N>
std::string quantity(double v, const std::array<Unit, N>& units, Draw& d) {
  const Unit& u = d.pick(units);
  return "\"" + number(v / u.factor) + " " + u.symbol + "\"";
}

template <std::size_t N>
std::string vec(const std::array<double, 3>& v, const std::array<Unit, N>& units, Draw& d) {
  return "[" + quantity(v[0], units, d) + ", " + quantity(v[1], units, d) + ", " +
         quantity(v[2], units, d) + "]";
}

std::string plain_vec(const std::array<double, 3>& v) {
  return "[" + number(v[0]) + ", " + number(v[1]) + ", " + number(v[2]) + "]";
}

std::array<double, 3> direction(Draw& d) {
  std::array<double, 3> v;
  do {
    v = {d.real(-1, 1), d.real(-1, 1), d.real(-1, 1)};
  } while (std::abs(v[0]) + std::abs(v[1]) + std::abs(v[2]) < 0.1);
  return v;
}

/// A fixed value or a [min, max] range, both > 0 (or >= 0).
template <std::size_t N>
std::string range(double lo, double hi, const std::array<Unit, N>& units, Draw& d) {
  const double a = d.real(lo, hi);
  if (d.chance()) return quantity(a, units, d);
  const double b = d.real(a, hi);
  return "[" + quantity(a, units, d) + ", " + quantity(b, units, d) + "]";
}

/// A subset of the choices as a TOML array of strings, in random order; `picked` holds it.
template <std::size_t N>
std::string subset(const std::array<const char*, N>& choices, Draw& d,
                   std::vector<std::string>& picked) {
  for (const char* c : choices) {
    if (d.chance()) picked.insert(picked.begin() + d.integer(0, int(picked.size())), c);
  }
  std::string out = "[";
  for (std::size_t i = 0; i < picked.size(); ++i) out += (i ? ", \"" : "\"") + picked[i] + "\"";
  return out + "]";
}

std::string tip_force(Draw& d) {
  std::string out = "{ magnitude = " + range(0.0, 500.0, kForce, d);
  switch (d.integer(0, 4)) {
    case 0: break;
    case 1: out += ", direction = \"lateral\""; break;
    case 2: out += ", direction = \"tangent\""; break;
    case 3: out += ", direction = \"random\""; break;
    default: out += ", direction = " + plain_vec(direction(d)); break;
  }
  if (d.chance()) {
    const int a = d.integer(1, 20);
    out += ", period = " +
           (d.chance() ? std::to_string(a)
                       : "[" + std::to_string(a) + ", " + std::to_string(d.integer(a, 30)) + "]");
  }
  return out + " }";
}

struct Context {
  bool mechanics = true;
  int steps_per_frame = 0;
  int frames = 1;
  bool walls = false;
  std::array<double, 3> lo{}, hi{};
  std::vector<std::string> materials;  // as TOML strings
};

void cell(std::ostringstream& out, Draw& d, const Context& x, int index) {
  out << "\n[[cell]]\n";
  if (d.chance(0.8)) out << "name = " << random_name(d, "~" + std::to_string(index)) << "\n";
  out << "material = " << x.materials[d.integer(0, int(x.materials.size()) - 1)] << "\n";
  // The domain is at least 40 µm across and cells start 15 µm inside it, so even with walls
  // a body (at most 6 µm plus roughness) lies inside.
  std::array<double, 3> center;
  for (int k = 0; k < 3; ++k) center[k] = d.real(x.lo[k] + 15, x.hi[k] - 15);
  out << "\n[cell.body]\ncenter = " << vec(center, kLength, d) << "\n";
  const int shape = d.integer(0, 2);
  double smallest = 0.0;
  if (shape == 2) {
    out << "shape = \"mesh\"\nfile = " << quoted(d.pick(kBodyFiles), d) << "\n";
  } else if (shape == 1) {
    smallest = d.real(1.0, 6.0);
    out << "shape = \"sphere\"\n";
    if (d.chance()) {
      out << "radius = " << quantity(smallest, kLength, d) << "\n";
    } else {
      const std::string r = quantity(smallest, kLength, d);
      out << "radii = [" << r << ", " << r << ", " << r << "]\n";
    }
  } else {
    std::array<double, 3> radii = {d.real(1, 6), d.real(1, 6), d.real(1, 6)};
    smallest = std::min({radii[0], radii[1], radii[2]});
    if (d.chance()) out << "shape = \"ellipsoid\"\n";
    // Through "um" only: a converted radius might no longer be the smallest by a last bit.
    out << "radii = " << vec(radii, kLength, d) << "\n";
  }
  if (d.chance())
    out << "orientation = " << vec({d.real(-3, 3), d.real(-3, 3), d.real(-3, 3)}, kAngle, d)
        << "\n";
  if (d.chance()) {
    const double amplitude = shape == 2 ? d.real(0, 1) : d.real(0, 0.5 * smallest);
    out << "roughness = { amplitude = " << quantity(amplitude, kLength, d)
        << ", scale = " << quantity(d.real(0.5, 5), kLength, d) << " }\n";
  }
  if (d.chance()) out << "mesh_size = " << quantity(d.real(0.6, 2.0), kLength, d) << "\n";

  const int count = d.integer(0, 4);
  const bool filopodia_material = count > 0 || d.chance();
  out << "\n[cell.filopodia]\ncount = " << count << "\n";
  if (filopodia_material) {
    out << "material = " << x.materials[d.integer(0, int(x.materials.size()) - 1)] << "\n";
  }
  if (count > 0 || d.chance(0.2)) {
    out << "length = " << range(0.5, 5, kLength, d) << "\nradius = " << range(0.05, 0.3, kLength, d)
        << "\n";
  }
  if (d.chance()) out << "segment_length = " << quantity(d.real(0.1, 0.5), kLength, d) << "\n";
  if (d.chance()) out << "bend = " << range(0.0, 1.0, kAngle, d) << "\n";
  if (d.chance()) out << "spread = " << quantity(d.real(0, 1.5), kAngle, d) << "\n";
  if (d.chance()) out << "min_spacing = " << quantity(d.real(0, 2), kLength, d) << "\n";
  if (d.chance()) out << "root = " << (d.chance() ? "\"pinned\"" : "\"clamped\"") << "\n";
  if (d.chance(0.4)) out << "tip_force = " << tip_force(d) << "\n";

  for (int i = d.integer(0, 2); i > 0; --i) {
    out << "\n[[cell.filopodium]]\ndirection = " << plain_vec(direction(d))
        << "\nlength = " << quantity(d.real(0.5, 5), kLength, d)
        << "\nradius = " << quantity(d.real(0.05, 0.3), kLength, d) << "\n";
    if (d.chance()) out << "bend = " << quantity(d.real(0, 1), kAngle, d) << "\n";
    if (d.chance()) out << "segment_length = " << quantity(d.real(0.1, 0.5), kLength, d) << "\n";
    if (d.chance()) out << "root = " << (d.chance() ? "\"pinned\"" : "\"clamped\"") << "\n";
    if (!filopodia_material || d.chance()) {
      out << "material = " << x.materials[d.integer(0, int(x.materials.size()) - 1)] << "\n";
    }
    if (d.chance(0.4)) out << "tip_force = " << tip_force(d) << "\n";
  }

  if (!x.mechanics && d.chance(0.6)) return;
  out << "\n[cell.trajectory]\n";
  const bool shift_given = d.chance();
  const double allowed = shift_given ? d.real(0.01, 0.1) : 0.03;  // 0.03 µm: the default
  if (shift_given) out << "max_shift_per_step = " << quantity(allowed, kLength, d) << "\n";
  if (x.mechanics || d.chance()) {
    out << "waypoints = [";
    int frame = 0;
    std::array<double, 3> at = center;
    for (int i = d.integer(1, 3); i > 0; --i) {
      const int gap = d.integer(1, 10);
      frame += gap;
      // Well within the shift the steps allow, through "um" only (as for radii).
      const double reach = 0.5 * (d.chance() ? allowed : std::min(allowed, 0.03)) * gap *
                           std::max(1, x.steps_per_frame);
      const auto dir = direction(d);
      const double norm = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
      for (int k = 0; k < 3; ++k) at[k] += reach * dir[k] / norm;
      out << "{ frame = " << frame << ", position = [\"" << number(at[0]) << " um\", \""
          << number(at[1]) << " um\", \"" << number(at[2]) << " um\"] }, ";
    }
    out << "]\n";
  }
  if (shape != 2 && d.chance()) {
    out << "core_radius = " << quantity(d.real(0.1, 0.9) * smallest, kLength, d) << "\n";
  }
}

void obstacle(std::ostringstream& out, Draw& d) {
  out << "\n[[obstacle]]\n";
  const auto point = [&] {
    return std::array<double, 3>{d.real(-50, 50), d.real(-50, 50), d.real(-50, 50)};
  };
  switch (d.integer(0, 4)) {
    case 0:
      out << "shape = \"plane\"\npoint = " << vec(point(), kLength, d)
          << "\nnormal = " << plain_vec(direction(d)) << "\n";
      break;
    case 1:
      out << "shape = \"box\"\ncenter = " << vec(point(), kLength, d) << "\nhalf_extents = "
          << vec({d.real(0.1, 10), d.real(0.1, 10), d.real(0.1, 10)}, kLength, d) << "\n";
      break;
    case 2:
      out << "shape = \"sphere\"\ncenter = " << vec(point(), kLength, d)
          << "\nradius = " << quantity(d.real(0.1, 10), kLength, d) << "\n";
      break;
    case 3:
      out << "shape = \"mesh\"\nfile = " << quoted(d.pick(kMeshObstacles), d) << "\n";
      if (d.chance()) out << "offset = " << vec(point(), kLength, d) << "\n";
      break;
    default:
      out << "shape = \"bullet\"\nfile = " << quoted(d.pick(kBulletFiles), d) << "\n";
      if (d.chance()) out << "offset = " << vec(point(), kLength, d) << "\n";
      break;
  }
}

}  // namespace

std::filesystem::path write_random_scene_files() {
  const auto dir = std::filesystem::temp_directory_path() / "filosim-random-scenes";
  std::filesystem::create_directories(dir);
  for (const auto* names : {kBodyFiles.data(), kMeshObstacles.data()}) {
    for (int i = 0; i < 3; ++i) std::ofstream(dir / names[i]) << "";
  }
  for (const char* name : kBulletFiles) std::ofstream(dir / name) << "";
  for (const char* name : kPsfFiles) std::ofstream(dir / name) << "";
  return dir;
}

std::string random_scene_text(std::uint64_t seed) {
  Draw d(seed);
  Context x;
  std::ostringstream out;
  out << "format = 1\n";

  out << "\n[effects]\n";
  x.mechanics = d.chance(0.7);
  if (!x.mechanics || d.chance()) out << "mechanics = " << (x.mechanics ? "true" : "false") << "\n";
  if (d.chance()) out << "filopodia = " << (d.chance() ? "true" : "false") << "\n";
  std::vector<std::string> collisions, optics;
  if (d.chance(0.8)) {
    out << "collisions = "
        << subset(std::array<const char*, 5>{"body-body", "body-filopodium",
                                             "filopodium-filopodium", "self", "obstacle"},
                  d, collisions)
        << "\n";
  }
  if (d.chance()) out << "tip_forces = " << (d.chance() ? "true" : "false") << "\n";
  const bool texture = d.chance(0.8);
  if (!texture || d.chance()) out << "texture = " << (texture ? "true" : "false") << "\n";
  if (d.chance(0.8)) {
    out << "optics = "
        << subset(std::array<const char*, 6>{"blur", "illumination", "shot-noise", "dark-current",
                                             "readout-noise", "background"},
                  d, optics)
        << "\n";
  }
  const bool blur = std::find(optics.begin(), optics.end(), "blur") != optics.end();

  out << "\n[scene]\n";
  if (d.chance(0.9)) out << "name = " << random_name(d, "") << "\n";
  out << "seed = " << (d.bits() >> 1) << "\n";
  x.frames = d.integer(1, 60);
  out << "frames = " << x.frames << "\n";
  if (d.chance()) out << "frame_interval = " << quantity(d.log_real(0.01, 600), kTime, d) << "\n";
  if (x.mechanics || d.chance(0.2)) {
    x.steps_per_frame = d.integer(1, 20);
    out << "steps_per_frame = " << x.steps_per_frame << "\n";
  }
  if (d.chance()) out << "time_step = " << quantity(d.log_real(1e-4, 1), kTime, d) << "\n";
  for (int k = 0; k < 3; ++k) {
    x.lo[k] = d.real(-60, 60);
    x.hi[k] = x.lo[k] + d.real(40, 120);
  }
  out << "domain = { min = " << vec(x.lo, kLength, d) << ", max = " << vec(x.hi, kLength, d)
      << " }\n";
  x.walls = d.chance(0.3);
  if (x.walls || d.chance()) out << "walls = " << (x.walls ? "true" : "false") << "\n";

  out << "\n[solver]\n";
  if (d.chance()) out << "engine = " << (d.chance() ? "\"fem\"" : "\"rigid\"") << "\n";
  if (d.chance()) out << "tolerance = " << number(d.log_real(1e-9, 1e-2)) << "\n";
  if (d.chance()) out << "max_iterations = " << d.integer(1, 100000) << "\n";
  if (d.chance()) out << "warm_start = " << (d.chance() ? "true" : "false") << "\n";
  const double contact = d.real(0.001, 0.05);
  out << "contact_distance = " << quantity(contact, kLength, d) << "\n";
  out << "alarm_distance = " << quantity(contact + d.real(0.3, 1.0), kLength, d) << "\n";
  if (d.chance()) out << "compliance = " << (d.chance() ? "\"exact\"" : "\"warped\"") << "\n";
  if (d.chance()) out << "free_motion_tolerance = " << number(d.log_real(1e-9, 0.5)) << "\n";
  if (d.chance()) out << "threads = " << d.integer(0, 64) << "\n";
  if (d.chance())
    out << "min_mass_ratio = " << number(d.chance(0.2) ? 0.0 : d.real(0, 0.1)) << "\n";
  if (d.chance()) out << "min_damping_ratio = " << number(d.real(0, 5)) << "\n";
  if (d.chance()) out << "filopodium_min_damping_ratio = " << number(d.real(0, 5)) << "\n";
  if (d.chance()) out << "max_step_motion = " << quantity(d.real(0.1, 5), kLength, d) << "\n";
  if (d.chance()) {
    out << "max_contact_force = " << quantity(d.real(1e3, 1e7), kForce, d) << "\n";
  }
  if (d.chance()) out << "on_infeasible = " << (d.chance() ? "\"stop\"" : "\"continue\"") << "\n";

  if (d.chance()) {
    out << "\n[medium]\nviscosity = \"" << number(d.real(0, 10)) << " mPa*s\"\n";
  }

  for (int i = d.integer(1, 3); i > 0; --i) {
    const std::string name = random_name(d, "#" + std::to_string(i));
    x.materials.push_back(name);
    out << "\n[materials." << name << "]\nyoung = " << quantity(d.log_real(10, 1e7), kPressure, d)
        << "\npoisson = " << number(d.real(-0.99, 0.49)) << "\n";
    if (d.chance()) out << "density = \"" << number(d.real(0.9, 1.2)) << " g/cm^3\"\n";
    if (d.chance()) out << "rayleigh_mass = \"" << number(d.real(0, 1)) << " 1/s\"\n";
    if (d.chance()) out << "rayleigh_stiffness = " << quantity(d.real(0, 1), kTime, d) << "\n";
  }

  for (int i = d.integer(0, 3); i > 0; --i) cell(out, d, x, i);
  for (int i = d.integer(0, 3); i > 0; --i) obstacle(out, d);

  if (!texture && d.chance(0.7)) {
    // no [texture]: it would only draw a warning
  } else {
    out << "\n[texture]\n";
    if (d.chance()) out << "noise = \"perlin\"\n";
    if (d.chance()) out << "feature_size = " << quantity(d.real(0.2, 5), kLength, d) << "\n";
    if (d.chance()) out << "octaves = " << d.integer(1, 8) << "\n";
    if (d.chance()) out << "persistence = " << number(d.real(0.01, 1)) << "\n";
    if (d.chance()) out << "contrast = " << number(d.real(0, 0.99)) << "\n";
    if (d.chance()) out << "particles_per_um3 = " << number(d.log_real(1, 1e4)) << "\n";
    if (d.chance()) out << "filopodium_brightness = " << number(d.real(0, 3)) << "\n";
  }

  const bool images = texture && d.chance(0.7);
  const bool phantom = texture && d.chance(0.3);
  out << "\n[microscope]\n";
  if (images || phantom || d.chance()) {
    out << "voxel_size = " << vec({d.real(0.1, 1), d.real(0.1, 1), d.real(0.2, 2)}, kLength, d)
        << "\n";
  }
  if (d.chance()) {
    out << "size = [" << d.integer(1, 512) << ", " << d.integer(1, 512) << ", " << d.integer(1, 128)
        << "]\n";
  }
  if (d.chance()) {
    out << "oversampling = [" << d.integer(1, 4) << ", " << d.integer(1, 4) << ", "
        << d.integer(1, 8) << "]\n";
  }
  out << "\n[microscope.psf]\n";
  const int model = d.integer(0, 2);
  const double index = d.real(1.0, 1.6);
  out << "model = " << std::array{"\"gaussian\"", "\"born-wolf\"", "\"file\""}[model] << "\n";
  if (model == 2 && (blur || d.chance())) {
    out << "file = " << quoted(d.pick(kPsfFiles), d) << "\n";
    if (blur || d.chance()) {
      out << "voxel_size = "
          << vec({d.real(0.05, 0.5), d.real(0.05, 0.5), d.real(0.1, 1)}, kLength, d) << "\n";
    }
  }
  out << "immersion_index = " << number(index)
      << "\nnumerical_aperture = " << number(d.real(0.1, 0.99) * index) << "\n";
  if (d.chance()) out << "emission_wavelength = " << quantity(d.real(0.4, 0.7), kLength, d) << "\n";
  if (d.chance())
    out << "excitation_wavelength = " << quantity(d.real(0.35, 0.6), kLength, d) << "\n";
  if (d.chance()) out << "confocal = " << (d.chance() ? "true" : "false") << "\n";
  if (d.chance()) out << "pinhole = " << number(d.real(0.1, 3)) << "\n";
  if (d.chance()) {
    out << "\n[microscope.illumination]\nmodel = \"paraboloid\"\nfalloff = "
        << number(d.real(0, 0.99)) << "\n";
  }
  out << "\n[microscope.camera]\nphotons_per_particle = " << number(d.real(0, 10))
      << "\nquantum_efficiency = " << number(d.real(0.01, 1))
      << "\nbackground = " << number(d.real(0, 5)) << "\ndark_current = " << number(d.real(0, 1))
      << "\nreadout_noise = " << number(d.real(0, 5)) << "\ngain = " << number(d.real(0.1, 5))
      << "\noffset = " << number(d.real(0, 500))
      << "\nbit_depth = " << std::array{8, 12, 16}[d.integer(0, 2)] << "\n";

  out << "\n[output]\nimages = " << (images ? "true" : "false")
      << "\nphantom = " << (phantom ? "true" : "false") << "\n";
  for (const char* key : {"labels", "meshes", "previews", "contacts"}) {
    if (d.chance()) out << key << " = " << (d.chance() ? "true" : "false") << "\n";
  }
  if (d.chance()) {
    constexpr char kFolder[] = "abcXYZ019_-";
    std::string sequence;
    for (int i = d.integer(1, 6); i > 0; --i) sequence += kFolder[d.integer(0, 10)];
    out << "sequence = \"" << sequence << "\"\n";
  }
  return out.str();
}

}  // namespace filosim::test
