#pragma once
// Small scenes for whole-run tests: one or two cells at a coarse mesh, few frames and steps,
// small frames. Each test states only what it changes; the rest is a scene that runs in
// seconds.
#include <filesystem>
#include <string>

namespace filosim::test {

struct SmallScene {
  int frames = 3;
  int steps_per_frame = 2;
  int cells = 1;          ///< 1 or 2 (the second to the right of the first, driven towards it)
  bool pressing = false;  ///< 2 cells start 0.1 µm apart and press on each other at once
  int filopodia = 2;      ///< generated filopodia per cell
  bool mechanics = true;
  bool filopodia_effect = true;
  std::string collisions = "[]";  ///< TOML array
  bool texture = true;
  std::string optics = "[]";  ///< TOML array
  bool images = true;
  bool labels = true;
  bool meshes = false;
  bool previews = true;
  bool phantom = false;
  bool contacts = false;   ///< output.contacts
  bool voxel_grid = true;  ///< microscope.voxel_size given (masks need it)
  std::string sequence = "01";
  int bit_depth = 16;
  std::string extra;  ///< appended verbatim (more tables)

  std::string toml() const;
};

/// A fresh, empty folder under the system's temporary folder, named for the test.
std::filesystem::path fresh_folder(const std::string& name);

/// Writes `toml` to `folder / name` and returns the path.
std::filesystem::path write_text(const std::filesystem::path& folder, const std::string& name,
                                 const std::string& toml);

/// The domain, grid and geometry of SmallScene (what tests compare the outputs against).
inline constexpr double kVoxelXY = 0.5, kVoxelZ = 1.0;      // µm
inline constexpr int kSizeX = 24, kSizeY = 16, kSizeZ = 8;  // voxels: domain 12 × 8 × 8 µm

}  // namespace filosim::test
