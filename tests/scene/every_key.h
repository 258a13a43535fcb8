#pragma once
// A scene that uses every key of the format (not a physically sensible one): the documentation
// check and the round-trip test read it. Files it names are created empty by write_every_key().
#include <filesystem>
#include <fstream>
#include <string>

namespace filosim::test {

inline const char* kEveryKey = R"(format = 1
[scene]
name = "every key"
seed = 42
frames = 5
frame_interval = "1 min"
steps_per_frame = 3
time_step = "10 ms"
domain = { min = ["0 um", "0 um", "0 um"], max = ["40 um", "40 um", "20 um"] }
walls = true

[effects]
mechanics = true
filopodia = true
collisions = ["body-body", "body-filopodium", "filopodium-filopodium", "self", "obstacle"]
tip_forces = true
texture = true
optics = ["blur", "illumination", "shot-noise", "dark-current", "readout-noise", "background"]

[solver]
engine = "fem"
tolerance = 1e-5
max_iterations = 500
warm_start = false
alarm_distance = "0.2 um"
contact_distance = "20 nm"
compliance = "exact"
threads = 2
min_mass_ratio = 0.02
min_damping_ratio = 3
filopodium_min_damping_ratio = 1.5
max_step_motion = "1.5 um"
max_contact_force = "20 nN"
on_infeasible = "stop"

[medium]
viscosity = "1.2 mPa*s"

[materials.body]
young = "10 kPa"
poisson = 0.45
density = "1.05 g/cm^3"
rayleigh_mass = "0.1 1/s"
rayleigh_stiffness = "0.1 s"

[materials.fil]
young = "500 kPa"
poisson = 0.4

[[cell]]
name = "first"
material = "body"
[cell.body]
shape = "ellipsoid"
center = ["10 um", "20 um", "10 um"]
radii = ["6 um", "5 um", "4 um"]
orientation = ["10 deg", "0 deg", "0.2 rad"]
roughness = { amplitude = "0.5 um", scale = "2.5 um" }
mesh_size = "0.9 um"
[cell.filopodia]
count = 4
material = "fil"
length = ["1 um", "2 um"]
radius = ["0.1 um", "0.2 um"]
segment_length = "0.3 um"
bend = ["0 deg", "30 deg"]
spread = "15 deg"
min_spacing = "1.5 um"
root = "pinned"
tip_force = { magnitude = ["100 pN", "200 pN"], direction = "lateral", period = [5, 10] }
[[cell.filopodium]]
direction = [1, 0, 0]
length = "2 um"
radius = "0.15 um"
bend = "20 deg"
segment_length = "0.2 um"
root = "clamped"
material = "fil"
tip_force = { magnitude = "150 pN", direction = [0, 1, 0], period = 7 }
[cell.trajectory]
waypoints = [{ frame = 4, position = ["10.3 um", "20 um", "10 um"] }]
max_shift_per_step = "0.05 um"
core_radius = "1 um"

[[cell]]
material = "body"
body = { shape = "mesh", file = "cell.msh", center = ["30 um", "20 um", "10 um"] }
trajectory = { waypoints = [{ frame = 4, position = ["29.8 um", "20 um", "10 um"] }] }

[[obstacle]]
shape = "sphere"
center = ["20 um", "35 um", "10 um"]
radius = "2 um"

[[obstacle]]
shape = "plane"
point = ["0 um", "0 um", "1 um"]
normal = [0, 0, 1]

[[obstacle]]
shape = "box"
center = ["20 um", "5 um", "10 um"]
half_extents = ["2 um", "1 um", "1 um"]

[[obstacle]]
shape = "mesh"
file = "wall.obj"
offset = ["0 um", "0 um", "2 um"]

[texture]
noise = "perlin"
feature_size = "1.5 um"
octaves = 3
persistence = 0.6
contrast = 0.4
particles_per_um3 = 800
filopodium_brightness = 2

[microscope]
voxel_size = ["0.2 um", "0.2 um", "0.5 um"]
size = [200, 200, 40]
oversampling = [2, 2, 4]
psf = { model = "file", file = "psf.tif", voxel_size = ["0.1 um", "0.1 um", "0.2 um"], numerical_aperture = 1.1, emission_wavelength = "520 nm", excitation_wavelength = "488 nm", immersion_index = 1.33, confocal = false, pinhole = 1.5 }
illumination = { model = "paraboloid", falloff = 0.2 }
camera = { photons_per_particle = 3, quantum_efficiency = 0.7, background = 1, dark_current = 0.1, readout_noise = 2, gain = 1.5, offset = 50, bit_depth = 12 }

[output]
images = true
labels = true
meshes = true
previews = false
phantom = true
contacts = true
sequence = "02"
)";

/// Writes the files the scene refers to (empty: the loader only checks they exist).
inline std::filesystem::path write_every_key_files() {
  const auto dir = std::filesystem::temp_directory_path() / "filosim-every-key";
  std::filesystem::create_directories(dir);
  for (const char* name : {"cell.msh", "wall.obj", "psf.tif"}) std::ofstream(dir / name) << "";
  return dir;
}

}  // namespace filosim::test
