#pragma once
// The scene as plain data (docs/scene-format.md, version 1), after defaults and unit conversion.
//
// Every quantity is in the internal units µm, s, pN, Pa (= pN/µm²), mg, rad; densities in
// mg/µm³. Ranges [min, max] are drawn per item by the geometry from seeded streams. Labels (cell,
// filopodium) count from 1. `where` members point at the scene text for later (geometric)
// errors.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/types.h"

namespace filosim {

/// A value drawn uniformly from [min, max] per item; min == max for a fixed value.
struct Range {
  double min = 0.0;
  double max = 0.0;
  bool is_fixed() const { return min == max; }
  bool operator==(const Range&) const = default;
};

struct IntRange {
  int min = 0;
  int max = 0;
  bool operator==(const IntRange&) const = default;
};

struct SceneInfo {
  std::string name;                 ///< shown in reports; default: the file stem
  std::uint64_t seed = 0;           ///< master seed of every random stream
  int frames = 0;                   ///< output frames, frame 0 = initial state; > 0
  double frame_interval_s = 120.0;  ///< acquisition interval, metadata only [s], > 0
  int steps_per_frame = 0;          ///< mechanical steps between frames; > 0 with mechanics
  double time_step_s = 0.01;        ///< mechanical time step h [s], > 0
  Vec3 domain_min_um = Vec3::Zero();
  Vec3 domain_max_um = Vec3::Zero();  ///< > domain_min_um componentwise
  bool walls = false;                 ///< the domain's faces are rigid obstacles
  bool operator==(const SceneInfo&) const = default;
};

/// Pair classes of effects.collisions (docs/scene-format.md, [effects]).
struct CollisionClasses {
  bool body_body = false;
  bool body_filopodium = false;
  bool filopodium_filopodium = false;
  bool self = false;
  bool obstacle = false;
  bool any() const {
    return body_body || body_filopodium || filopodium_filopodium || self || obstacle;
  }
  bool operator==(const CollisionClasses&) const = default;
};

/// Effects of effects.optics.
struct OpticsEffects {
  bool blur = false;
  bool illumination = false;
  bool shot_noise = false;
  bool dark_current = false;
  bool readout_noise = false;
  bool background = false;
  bool any() const {
    return blur || illumination || shot_noise || dark_current || readout_noise || background;
  }
  bool operator==(const OpticsEffects&) const = default;
};

struct Effects {
  bool mechanics = true;
  bool filopodia = true;
  CollisionClasses collisions;
  bool tip_forces = false;  ///< resolved: true if any cell defines tip forces, unless set
  bool texture = true;
  OpticsEffects optics;
  bool operator==(const Effects&) const = default;
};

enum class Engine { fem, rigid };
/// How the constraint layer gets a body's compliance (mechanics/tet_body.h).
enum class ComplianceMode { exact, warped };
/// What a run does after a step whose constraints cannot all be met (solver.on_infeasible).
enum class InfeasiblePolicy { continue_run, stop };

struct SolverSettings {
  Engine engine = Engine::fem;
  double tolerance = 1e-6;    ///< PGS stop, relative to contact_distance; > 0
  int max_iterations = 1000;  ///< PGS sweep limit; > 0
  bool warm_start = true;
  double alarm_distance_um = 0.3;     ///< pairs closer than this get a contact row; > contact
  double contact_distance_um = 0.01;  ///< gap kept between surfaces; > 0
  /// Contact rows whose free gap exceeds contact_distance by more than this start outside the
  /// step's constraint problem and are checked at its correction (sim/deferred_rows.h) [µm]; > 0
  double defer_margin_um = 0.05;
  ComplianceMode compliance = ComplianceMode::warped;
  /// warped: relative error (energy norm) the bodies' free-motion conjugate gradients stop at;
  /// in (0, 1)
  double free_motion_tolerance = 1e-5;
  int threads = 0;               ///< 0 = all cores
  double min_mass_ratio = 0.01;  ///< mass floor m >= c h² K_ii; >= 0
  /// The floor of a body is lowered until its slowest mode reaches this damping ratio; 0: kept
  /// whole. >= 0
  double min_damping_ratio = 2.0;
  /// The same for each filopodium with a clamped root (a pinned one keeps its floor whole,
  /// docs/scene-format.md says why); 0: kept whole. >= 0
  double filopodium_min_damping_ratio = 2.0;
  /// A node moving farther in one step stops the run as diverged [µm]; > 0
  double max_step_motion_um = 2.0;
  /// The largest force one constraint row may carry [pN]; a step that would need more cannot
  /// be met (solver.on_infeasible). > 0
  double max_contact_force_pn = 1e6;
  InfeasiblePolicy on_infeasible = InfeasiblePolicy::continue_run;
  bool operator==(const SolverSettings&) const = default;
};

/// The fluid around the cells ([medium]): its drag acts on filopodia.
struct MediumSpec {
  double viscosity_pa_s = 1e-3;  ///< μ [Pa·s = pN·s/µm²], water; >= 0
  bool operator==(const MediumSpec&) const = default;
};

struct Material {
  std::string name;
  double young_pa = 0.0;              ///< Young's modulus E [Pa], > 0
  double poisson = 0.0;               ///< Poisson ratio ν, in (−1, 0.5)
  double density_mg_per_um3 = 1e-9;   ///< mass density [mg/µm³] (1000 kg/m³), > 0
  double rayleigh_mass_per_s = 0.0;   ///< r_M in D = r_M M + r_K K [1/s], >= 0
  double rayleigh_stiffness_s = 0.0;  ///< r_K [s], >= 0
  bool operator==(const Material&) const = default;
};

enum class BodyShape { ellipsoid, sphere, mesh };

struct BodySpec {
  BodyShape shape = BodyShape::ellipsoid;
  Vec3 center_um = Vec3::Zero();        ///< initial centroid (for meshes: the rest centroid)
  Vec3 radii_um = Vec3::Zero();         ///< semi-axes (sphere: all equal); > 0
  Vec3 orientation_rad = Vec3::Zero();  ///< rotations about world x, then y, then z
  double roughness_amplitude_um = 0.0;  ///< smooth radial perturbation; >= 0
  double roughness_scale_um = 3.0;      ///< feature size of the perturbation; > 0
  double mesh_size_um = 1.0;            ///< target tetrahedron edge length; > 0
  std::string file;                     ///< shape = mesh: absolute path of a .msh or .vtu
  bool operator==(const BodySpec&) const = default;
};

enum class RootKind { clamped, pinned };
enum class TipDirection { lateral, tangent, random, vector };

struct TipForceSpec {
  bool present = false;  ///< false: no tip force on these filopodia
  Range magnitude_pn;    ///< amplitude [pN], >= 0
  TipDirection direction = TipDirection::lateral;
  Vec3 direction_vector = Vec3::Zero();  ///< direction = vector: world direction (normalised)
  bool periodic = false;                 ///< a new direction every `period` frames
  IntRange period_frames;                ///< >= 1
  bool operator==(const TipForceSpec&) const = default;
};

/// [cell.filopodia]: generated filopodia.
struct FilopodiaSpec {
  int count = 0;
  std::string material;
  Range length_um;                           ///< rest length; > 0
  Range radius_um;                           ///< beam radius; > 0
  double segment_length_um = 0.25;           ///< target element length; > 0
  Range bend_rad;                            ///< total turning of the rest centreline; >= 0
  double spread_rad = 0.349065850398865915;  ///< 20°: deviation from the surface normal
  double min_spacing_um = 1.0;               ///< minimal distance between roots; >= 0
  RootKind root = RootKind::clamped;
  TipForceSpec tip_force;
  bool operator==(const FilopodiaSpec&) const = default;
};

/// [[cell.filopodium]]: one explicit filopodium.
struct ExplicitFilopodiumSpec {
  Vec3 direction = Vec3::UnitX();  ///< from the centroid; the root is where this ray leaves
  double length_um = 0.0;
  double radius_um = 0.0;
  double bend_rad = 0.0;
  double segment_length_um = 0.25;
  RootKind root = RootKind::clamped;
  std::string material;  ///< default: the cell's filopodia.material
  TipForceSpec tip_force;
  SourceLocation where;
  bool operator==(const ExplicitFilopodiumSpec& o) const {
    return direction == o.direction && length_um == o.length_um && radius_um == o.radius_um &&
           bend_rad == o.bend_rad && segment_length_um == o.segment_length_um && root == o.root &&
           material == o.material && tip_force == o.tip_force;
  }
};

struct Waypoint {
  int frame = 0;
  Vec3 position_um = Vec3::Zero();
  bool operator==(const Waypoint&) const = default;
};

struct TrajectorySpec {
  std::vector<Waypoint> waypoints;  ///< increasing frames
  double max_shift_per_step_um = 0.03;
  double core_radius_um = 0.0;  ///< resolved: 0.3 × the smallest semi-axis by default
  bool operator==(const TrajectorySpec&) const = default;
};

/// The core radius of a trajectory that does not give one: 0.3 × the smallest semi-axis; 0 for
/// a mesh body (the geometry resolves it from the mesh).
inline double default_core_radius(const BodySpec& body) {
  return body.shape == BodyShape::mesh ? 0.0 : 0.3 * body.radii_um.minCoeff();
}

struct CellSpec {
  int label = 0;  ///< 1, 2, ... in file order
  std::string name;
  std::string material;
  BodySpec body;
  FilopodiaSpec filopodia;
  std::vector<ExplicitFilopodiumSpec> explicit_filopodia;
  TrajectorySpec trajectory;
  SourceLocation where;  ///< the cell's table, for geometric errors
  bool operator==(const CellSpec& o) const {
    return label == o.label && name == o.name && material == o.material && body == o.body &&
           filopodia == o.filopodia && explicit_filopodia == o.explicit_filopodia &&
           trajectory == o.trajectory;
  }
};

enum class ObstacleShape { plane, box, sphere, mesh, bullet };

struct ObstacleSpec {
  ObstacleShape shape = ObstacleShape::plane;
  Vec3 point_um = Vec3::Zero();         ///< plane
  Vec3 normal = Vec3::UnitZ();          ///< plane (normalised)
  Vec3 center_um = Vec3::Zero();        ///< box, sphere
  Vec3 half_extents_um = Vec3::Zero();  ///< box
  double radius_um = 0.0;               ///< sphere
  std::string file;                     ///< mesh (OBJ/STL), bullet (.bullet): absolute path
  Vec3 offset_um = Vec3::Zero();        ///< mesh, bullet: translation added to the file's
  SourceLocation where;
  bool operator==(const ObstacleSpec& o) const {
    return shape == o.shape && point_um == o.point_um && normal == o.normal &&
           center_um == o.center_um && half_extents_um == o.half_extents_um &&
           radius_um == o.radius_um && file == o.file && offset_um == o.offset_um;
  }
};

struct TextureSpec {
  std::string noise = "perlin";
  double feature_size_um = 2.0;
  int octaves = 4;
  double persistence = 0.5;
  double contrast = 0.5;  ///< in [0, 1)
  double particles_per_um3 = 1000.0;
  double filopodium_brightness = 1.5;
  bool operator==(const TextureSpec&) const = default;
};

enum class PsfModel { gaussian, born_wolf, file };

struct PsfSpec {
  PsfModel model = PsfModel::gaussian;
  std::string file;                   ///< model = file: absolute path of a 3D TIFF
  Vec3 voxel_size_um = Vec3::Zero();  ///< model = file: the PSF's voxel size
  double numerical_aperture = 1.2;
  double emission_wavelength_um = 0.51;
  double excitation_wavelength_um = 0.488;
  double immersion_index = 1.33;
  bool confocal = true;
  double pinhole_airy_units = 1.0;
  bool operator==(const PsfSpec&) const = default;
};

struct CameraSpec {
  double photons_per_particle = 2.0;
  double quantum_efficiency = 0.8;
  double background = 2.0;     ///< expected background photons per voxel
  double dark_current = 0.06;  ///< expected dark electrons per voxel per frame
  double readout_noise = 1.5;  ///< electrons, standard deviation
  double gain = 1.0;           ///< grey levels per electron
  double offset = 100.0;       ///< grey level of zero signal
  int bit_depth = 16;          ///< 8, 12 or 16
  bool operator==(const CameraSpec&) const = default;
};

struct MicroscopeSpec {
  bool has_voxel_size = false;  ///< microscope.voxel_size given
  Vec3 voxel_size_um = Vec3::Zero();
  Vec3i size = Vec3i::Zero();  ///< resolved: from the domain when not given
  Vec3i oversampling = Vec3i(2, 2, 8);
  PsfSpec psf;
  std::string illumination_model = "paraboloid";
  double illumination_falloff = 0.3;
  CameraSpec camera;
  bool operator==(const MicroscopeSpec&) const = default;
};

struct OutputSpec {
  bool images = true;  ///< resolved: default true if texture is on
  bool labels = true;
  bool meshes = false;
  bool previews = true;
  bool phantom = false;
  bool contacts = false;  ///< debug: a VTK file of contact points and normals per frame
  std::string sequence = "01";
  bool operator==(const OutputSpec&) const = default;
};

struct Scene {
  int format = 1;
  std::string source_file;  ///< absolute path of the scene file ("" for scenes built in code)
  SceneInfo info;
  Effects effects;
  SolverSettings solver;
  MediumSpec medium;
  std::map<std::string, Material> materials;
  std::vector<CellSpec> cells;
  std::vector<ObstacleSpec> obstacles;
  TextureSpec texture;
  MicroscopeSpec microscope;
  OutputSpec output;
  std::vector<Diagnostic> warnings;  ///< from loading (effects configured but off, ...)

  /// The material of that name; the loader guarantees every reference exists.
  const Material& material(const std::string& name) const { return materials.at(name); }

  bool operator==(const Scene& o) const {
    return format == o.format && info == o.info && effects == o.effects && solver == o.solver &&
           medium == o.medium && materials == o.materials && cells == o.cells &&
           obstacles == o.obstacles && texture == o.texture && microscope == o.microscope &&
           output == o.output;
  }
};

/// Total mechanical steps of a run: (frames − 1) × steps_per_frame (0 without mechanics).
inline long total_steps(const Scene& s) {
  return s.effects.mechanics ? static_cast<long>(s.info.frames - 1) * s.info.steps_per_frame : 0;
}

}  // namespace filosim
