#pragma once
// A cut of a scene file for CI: frames [first, first + frames) of the same scene (geometry,
// materials, filopodia, seed), writing only what the whole-scene checks read: meshes,
// ground-truth masks and tracks, contacts.csv. Texture, optics, images and previews are
// switched off, which leaves the mechanics as it is (the texture only follows the geometry).
//
// A cut that starts later (first > 0) starts each cell where its trajectory has its core at
// frame `first`, at rest, with the waypoints after it re-based: the mechanics of the frames
// before are skipped (a full paper run takes many minutes on the CI machine), so the bodies
// start undeformed and the filopodia unbent there. The cells' own geometry is drawn in each
// body's frame and does not depend on where the body is; filopodium placement avoids the other
// cells, so `first` must be before the first contact.
//
// Only what the paper scenes use is understood: lengths in "um", positions as arrays of three
// quantity strings; relative file paths are not rewritten.
#include <filesystem>

namespace filosim::test {

struct CutSpec {
  int first_frame = 0;  ///< of the original scene, ≥ 0
  int frames = 1;       ///< frames of the cut, frame 0 (= original frame first_frame) included
  int threads = 0;      ///< solver.threads
};

/// Writes `folder`/<stem>_cut.toml and returns its path. Throws std::runtime_error when the
/// scene cannot be parsed or uses what the cut does not understand.
std::filesystem::path write_scene_cut(const std::filesystem::path& scene,
                                      const std::filesystem::path& folder, const CutSpec& cut);

}  // namespace filosim::test
