#include "scene_cut.h"

#include <toml++/toml.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/types.h"

namespace filosim::test {

namespace fs = std::filesystem;

namespace {

toml::table& table_at(toml::table& parent, const char* key) {
  if (!parent.contains(key)) parent.insert(key, toml::table{});
  toml::table* t = parent[key].as_table();
  if (t == nullptr) throw std::runtime_error(std::string("scene key '") + key + "' is not a table");
  return *t;
}

double micrometres(const toml::node* n) {
  const std::string* s = n != nullptr ? n->as_string() ? &n->as_string()->get() : nullptr : nullptr;
  double v = 0.0;
  char unit[8] = {};
  if (s == nullptr || std::sscanf(s->c_str(), "%lf %7s", &v, unit) != 2 ||
      std::string(unit) != "um")
    throw std::runtime_error("scene cut: expected a length \"<number> um\"");
  return v;
}

Vec3 position(const toml::node* n) {
  const toml::array* a = n != nullptr ? n->as_array() : nullptr;
  if (a == nullptr || a->size() != 3) throw std::runtime_error("scene cut: expected 3 lengths");
  return {micrometres(a->get(0)), micrometres(a->get(1)), micrometres(a->get(2))};
}

toml::array position_node(const Vec3& p) {
  toml::array a;
  for (int k = 0; k < 3; ++k) {
    char text[64];
    std::snprintf(text, sizeof text, "%.15g um", p[k]);
    a.push_back(std::string(text));
  }
  return a;
}

struct Waypoint {
  int frame;
  Vec3 position;
};

// Moves the cell to its trajectory's position at `first` and re-bases the waypoints after it.
void cut_trajectory(toml::table& cell, int first) {
  toml::table& body = table_at(cell, "body");
  toml::table& trajectory = table_at(cell, "trajectory");
  std::vector<Waypoint> waypoints{{0, position(body.get("center"))}};
  const toml::array* list = trajectory["waypoints"].as_array();
  if (list == nullptr) throw std::runtime_error("scene cut: a cell without waypoints");
  for (const toml::node& w : *list) {
    const toml::table& t = *w.as_table();
    waypoints.push_back({static_cast<int>(t["frame"].value_or(0)), position(t.get("position"))});
  }
  Vec3 start = waypoints.back().position;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const Waypoint &a = waypoints[i - 1], &b = waypoints[i];
    if (first <= b.frame && b.frame > a.frame) {
      const double s = double(std::max(first, a.frame) - a.frame) / double(b.frame - a.frame);
      start = a.position + s * (b.position - a.position);
      break;
    }
  }
  toml::array rebased;
  rebased.push_back(toml::table{{"frame", 0}, {"position", position_node(start)}});
  for (const Waypoint& w : waypoints) {
    if (w.frame > first)
      rebased.push_back(
          toml::table{{"frame", w.frame - first}, {"position", position_node(w.position)}});
  }
  body.insert_or_assign("center", position_node(start));
  trajectory.insert_or_assign("waypoints", std::move(rebased));
}

}  // namespace

fs::path write_scene_cut(const fs::path& scene, const fs::path& folder, const CutSpec& c) {
  toml::table t;
  try {
    t = toml::parse_file(scene.string());
  } catch (const toml::parse_error& e) {
    throw std::runtime_error(scene.string() + ": " + std::string(e.description()));
  }
  table_at(t, "scene").insert_or_assign("frames", c.frames);
  if (c.first_frame > 0) {
    toml::array* cells = t["cell"].as_array();
    if (cells == nullptr) throw std::runtime_error(scene.string() + ": no [[cell]]");
    for (toml::node& cell : *cells) cut_trajectory(*cell.as_table(), c.first_frame);
  }
  toml::table& effects = table_at(t, "effects");
  effects.insert_or_assign("texture", false);
  effects.insert_or_assign("optics", toml::array{});
  table_at(t, "solver").insert_or_assign("threads", c.threads);
  // Only the voxel grid of the masks is kept from the microscope: its optics are off.
  toml::table& microscope = table_at(t, "microscope");
  for (const char* key : {"psf", "illumination", "camera", "oversampling"}) microscope.erase(key);
  t.insert_or_assign("output", toml::table{{"images", false},
                                           {"labels", true},
                                           {"meshes", true},
                                           {"previews", false},
                                           {"phantom", false},
                                           {"contacts", false}});
  fs::create_directories(folder);
  const fs::path cut = folder / (scene.stem().string() + "_cut.toml");
  std::ofstream out(cut);
  out << t << '\n';
  if (!out) throw std::runtime_error("cannot write " + cut.string());
  return cut;
}

}  // namespace filosim::test
