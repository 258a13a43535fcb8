#include "geometry/run_estimate.h"

#include <cstdio>

namespace filosim {
namespace {

std::string grouped(long long n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

std::string size_words(double megabytes) {
  char text[32];
  if (megabytes >= 1000.0) {
    std::snprintf(text, sizeof(text), "%.3g GB", megabytes / 1000.0);
  } else {
    std::snprintf(text, sizeof(text), "%.3g MB", megabytes);
  }
  return text;
}

}  // namespace

RunEstimate estimate_run(const Scene& scene, const Geometry& geometry) {
  RunEstimate e;
  for (const CellGeometry& c : geometry.cells) {
    e.body_nodes += c.mesh.node_count();
    e.body_tets += c.mesh.tet_count();
  }
  e.filopodia = static_cast<long long>(geometry.filopodia.size());
  for (const FilopodiumGeometry& f : geometry.filopodia) e.filopodium_nodes += f.node_count();
  e.unknowns = 3 * e.body_nodes + 6 * e.filopodium_nodes;
  if (scene.effects.mechanics) {
    e.steps = static_cast<long long>(scene.info.frames - 1) * scene.info.steps_per_frame;
  }
  const MicroscopeSpec& m = scene.microscope;
  if (m.has_voxel_size) {
    e.frame_voxels = m.size;
    const double voxels = static_cast<double>(m.size.cast<long long>().prod());
    const double image_bytes = m.camera.bit_depth <= 8 ? 1.0 : 2.0;
    double bytes = 0.0;
    if (scene.output.images) bytes += image_bytes * voxels;
    // SEG and TRA, and one FIL mask (written where filopodia exist), uint16.
    if (scene.output.labels) bytes += 2.0 * voxels * (e.filopodia > 0 ? 3.0 : 2.0);
    if (scene.output.phantom) bytes += 4.0 * voxels;
    e.megabytes_per_frame = bytes / 1e6;
    e.megabytes = e.megabytes_per_frame * scene.info.frames;
  }
  return e;
}

std::vector<std::string> describe(const RunEstimate& e) {
  std::vector<std::string> lines;
  lines.push_back("bodies: " + grouped(e.body_nodes) + " nodes, " + grouped(e.body_tets) +
                  " tetrahedra; filopodia: " + grouped(e.filopodia) + " with " +
                  grouped(e.filopodium_nodes) + " beam nodes");
  if (e.steps > 0) {
    lines.push_back("mechanics: " + grouped(e.unknowns) + " unknowns over " + grouped(e.steps) +
                    " steps");
  } else {
    lines.push_back("mechanics: off");
  }
  if (e.frame_voxels.minCoeff() > 0) {
    char text[160];
    std::snprintf(text, sizeof(text), "frames: %d x %d x %d voxels, %s each, %s in all",
                  e.frame_voxels.x(), e.frame_voxels.y(), e.frame_voxels.z(),
                  size_words(e.megabytes_per_frame).c_str(), size_words(e.megabytes).c_str());
    lines.emplace_back(text);
  }
  return lines;
}

}  // namespace filosim
