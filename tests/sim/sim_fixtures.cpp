#include "sim_fixtures.h"

#include "geometry/build_geometry.h"
#include "scene/loader.h"
#include "support/test_paths.h"

namespace filosim::test {

Scene validation_scene(const std::string& file) {
  return load_scene(std::string(::filosim::test::source_dir()) + "/scenes/validation/" + file);
}

SceneRun::SceneRun(Scene scene) : scene_(std::move(scene)) {
  geometry_ = build_geometry(scene_);
  sim_ = std::make_unique<Simulation>(scene_, geometry_);
}

SceneRun::SceneRun(Scene scene, Geometry geometry)
    : scene_(std::move(scene)), geometry_(std::move(geometry)) {
  sim_ = std::make_unique<Simulation>(scene_, geometry_);
}

Mat3X in_root_frame(const Mat3X& x, const Quat& q0) {
  Mat3X local(3, x.cols());
  for (Eigen::Index i = 0; i < x.cols(); ++i) local.col(i) = q0.inverse() * (x.col(i) - x.col(0));
  return local;
}

Vec3 core_translation(const SceneRun& run, const Frame& f, int cell) {
  const auto c = static_cast<std::size_t>(cell);
  const Mat3X& rest = run.geometry().cells[c].mesh.rest_positions;
  Vec3 sum = Vec3::Zero();
  const auto& core = run.sim().core_nodes(cell);
  for (Eigen::Index n : core) sum += f.body_positions[c].col(n) - rest.col(n);
  return sum / static_cast<double>(core.size());
}

}  // namespace filosim::test
