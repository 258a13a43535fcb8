#include "small_scene.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace filosim::test {
namespace {

const char* on(bool b) { return b ? "true" : "false"; }

void cell(std::ostringstream& s, int filopodia, const char* center, const char* goal) {
  s << "\n[[cell]]\nmaterial = \"body\"\n"
    << "body = { shape = \"sphere\", center = " << center
    << ", radius = \"2 um\", mesh_size = \"1.2 um\" }\n";
  if (filopodia > 0) {
    s << "filopodia = { count = " << filopodia
      << ", material = \"fil\", length = [\"0.8 um\", \"1.2 um\"], radius = \"0.2 um\", "
         "segment_length = \"0.4 um\", tip_force = { magnitude = \"20 pN\" } }\n";
  }
  s << "trajectory = { waypoints = [ { frame = 10, position = " << goal << " } ] }\n";
}

}  // namespace

std::string SmallScene::toml() const {
  std::ostringstream s;
  s << "format = 1\n[scene]\nseed = 4\nframes = " << frames << '\n';
  if (mechanics) s << "steps_per_frame = " << steps_per_frame << '\n';
  s << "domain = { min = [\"0 um\", \"0 um\", \"0 um\"], max = [\"12 um\", \"8 um\", \"8 um\"] }\n"
    << "[effects]\nmechanics = " << on(mechanics) << "\nfilopodia = " << on(filopodia_effect)
    << "\ncollisions = " << collisions << "\ntexture = " << on(texture) << "\noptics = " << optics
    << '\n'
    << "[materials.body]\nyoung = \"10 kPa\"\npoisson = 0.45\nrayleigh_mass = \"0.1 1/s\"\n"
       "rayleigh_stiffness = \"0.1 s\"\n"
    << "[materials.fil]\nyoung = \"500 kPa\"\npoisson = 0.4\nrayleigh_mass = \"0.1 1/s\"\n"
       "rayleigh_stiffness = \"0.1 s\"\n";
  if (cells < 1 || cells > 2) throw std::invalid_argument("SmallScene: 1 or 2 cells");
  // Cores move 0.3 µm over 10 frames: small shifts per step for any steps_per_frame >= 1.
  if (cells == 1) {
    cell(s, filopodia, R"(["6 um", "4 um", "4 um"])", R"(["6.3 um", "4 um", "4 um"])");
  } else if (pressing) {
    cell(s, filopodia, R"(["3.95 um", "4 um", "4 um"])", R"(["4.25 um", "4 um", "4 um"])");
    cell(s, filopodia, R"(["8.05 um", "4 um", "4 um"])", R"(["7.75 um", "4 um", "4 um"])");
  } else {
    cell(s, filopodia, R"(["3.2 um", "4 um", "4 um"])", R"(["3.5 um", "4 um", "4 um"])");
    cell(s, filopodia, R"(["8.8 um", "4 um", "4 um"])", R"(["8.5 um", "4 um", "4 um"])");
  }
  s << "[microscope]\n";
  if (voxel_grid) {
    s << "voxel_size = [\"" << kVoxelXY << " um\", \"" << kVoxelXY << " um\", \"" << kVoxelZ
      << " um\"]\n";
  }
  s << "oversampling = [2, 2, 2]\n"
    << "camera = { bit_depth = " << bit_depth << " }\n"
    << "[texture]\nparticles_per_um3 = 50\n"
    << "[output]\nimages = " << on(images) << "\nlabels = " << on(labels)
    << "\nmeshes = " << on(meshes) << "\npreviews = " << on(previews)
    << "\nphantom = " << on(phantom) << "\ncontacts = " << on(contacts) << "\nsequence = \""
    << sequence << "\"\n"
    << extra;
  return s.str();
}

std::filesystem::path fresh_folder(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / "filosim-tests" / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

std::filesystem::path write_text(const std::filesystem::path& folder, const std::string& name,
                                 const std::string& toml) {
  const auto p = folder / name;
  std::ofstream(p) << toml;
  return p;
}

}  // namespace filosim::test
