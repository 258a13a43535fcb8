// Mesh obstacles hold in whole runs through the CLI (issue 22): a sphere pushed 1.1 µm into a
// box, and two filopodia pressed onto its top and over its edge, with the box given as OBJ or
// STL, coarse (12 faces) or fine (972), and as the exact box shape for reference. Each run's
// exported meshes are audited against the box (as a body of 6 tetrahedra, by the independent
// interpenetration audit of tests/support): no point of a cell deeper in it than 0.02 µm, and
// the run's own report says the same. Before the fix the OBJ box diverged at the first contact
// (2e10 pN; 4.1 GB for the fine box).
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/process.h"
#include "box_mesh.h"
#include "pipeline/small_scene.h"
#include "support/run_outputs.h"

namespace filosim::test {
namespace {

namespace fs = std::filesystem;

constexpr double kTolerance = 0.02;  // µm, audited penetration
constexpr int kBoxLabel = 9;         // the box's label in the audit

struct Box {
  Vec3 lo, hi;
};
// The sphere's box, its top at z = 0; the filopodia's, its −x side just under one tip.
const Box kSphereBox{Vec3(-4, -4, -4), Vec3(4, 4, 0)};
const Box kFilopodiumBox{Vec3(-1.3, -4, -4), Vec3(4, 4, 0)};

// A 2.5 µm sphere starting 0.1 µm above the top, its core driven 1.1 µm down in 5 frames.
const char* const kSphereCell = R"(
[[cell]]
name = "pushed"
material = "body"
body = { shape = "sphere", center = ["0 um", "0 um", "2.6 um"], radius = "2.5 um", mesh_size = "0.6 um" }
trajectory = { core_radius = "1 um", waypoints = [ { frame = 5, position = ["0 um", "0 um", "1.5 um"] } ] }
)";

// A 1.5 µm sphere with two filopodia whose tips start 0.1 µm above the top: one over the
// middle (the coarse top's diagonal), one just beyond the −x edge; driven 0.6 µm down.
const char* const kFilopodiumCell = R"(
[materials.filopodium]
young = "500 kPa"
poisson = 0.4
rayleigh_mass = "0.1 1/s"
rayleigh_stiffness = "0.1 s"

[[cell]]
name = "reaching"
material = "body"
body = { shape = "sphere", center = ["0 um", "0 um", "3.2 um"], radius = "1.5 um", mesh_size = "0.5 um" }
filopodia = { material = "filopodium" }
filopodium = [ { direction = [0.45, 0.45, -1], length = "2 um", radius = "0.15 um" },
               { direction = [-0.45, 0, -1], length = "1.73 um", radius = "0.15 um" } ]
trajectory = { waypoints = [ { frame = 5, position = ["0 um", "0 um", "2.6 um"] } ] }
)";

std::string scene_text(const std::string& cell, const std::string& obstacle) {
  return std::string(R"(format = 1
[scene]
name = "pressed into a mesh obstacle"
seed = 1
frames = 6
steps_per_frame = 10
time_step = "0.01 s"
domain = { min = ["-6 um", "-6 um", "-5 um"], max = ["6 um", "6 um", "7 um"] }

[effects]
collisions = ["obstacle"]
texture = false

[materials.body]
young = "10 kPa"
poisson = 0.45
rayleigh_mass = "0.1 1/s"
rayleigh_stiffness = "0.1 s"

[output]
meshes = true
images = false
labels = true
previews = false
)") + cell +
         "\n[[obstacle]]\n" + obstacle;
}

std::string toml_vector(const Vec3& v) {
  char text[128];
  std::snprintf(text, sizeof text, "[\"%.17g um\", \"%.17g um\", \"%.17g um\"]", v.x(), v.y(),
                v.z());
  return text;
}

// The box as the audit's body: six tetrahedra around its main diagonal, positively oriented.
AuditBody audit_box(const Box& box) {
  AuditBody b;
  b.cell = kBoxLabel;
  b.nodes.resize(3, 8);
  for (int i = 0; i < 8; ++i) {
    b.nodes.col(i) = Vec3(i & 1 ? box.hi.x() : box.lo.x(), i & 2 ? box.hi.y() : box.lo.y(),
                          i & 4 ? box.hi.z() : box.lo.z());
  }
  const int around[7] = {1, 3, 2, 6, 4, 5, 1};
  b.tets.resize(4, 6);
  for (int k = 0; k < 6; ++k) {
    Eigen::Vector4i t(0, around[k], around[k + 1], 7);
    const Vec3 x0 = b.nodes.col(t[0]);
    const double volume =
        (b.nodes.col(t[1]) - x0).cross(b.nodes.col(t[2]) - x0).dot(b.nodes.col(t[3]) - x0);
    if (volume < 0.0) std::swap(t[1], t[2]);
    b.tets.col(k) = t;
  }
  return b;
}

struct Outcome {
  double audited_um = INFINITY;  ///< the deepest signed distance to the box over all frames
  double reported_um = 0.0;      ///< run.json mechanics.max_penetration_um
  double last_force_pn = 0.0;    ///< contacts.csv: the last frame's total force on the box
  double seconds = 0.0;
  long max_rss_kb = 0;  ///< of the largest child so far
};

// Runs `cell` against `obstacle` (a TOML table body) and audits the frames against `box`.
Outcome run_against(const std::string& name, const std::string& cell, const Box& box,
                    const std::string& format, int divisions) {
  const fs::path dir = fresh_folder("mesh-obstacle-" + name);
  std::string obstacle;
  if (format == "box") {
    obstacle = "shape = \"box\"\ncenter = " + toml_vector(0.5 * (box.lo + box.hi)) +
               "\nhalf_extents = " + toml_vector(0.5 * (box.hi - box.lo)) + "\n";
  } else {
    const std::string file = format == "obj" ? "box.obj" : "box.stl";
    write_mesh_file(dir / file, format, box_surface(box.lo, box.hi, divisions));
    obstacle = "shape = \"mesh\"\nfile = \"" + file + "\"\n";
  }
  const fs::path scene = write_text(dir, "scene.toml", scene_text(cell, obstacle));
  const fs::path out = dir / "out";
  const ProcessResult r = run_filosim({"run", scene.string(), "-o", out.string()});
  EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
  Outcome o;
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  o.max_rss_kb = usage.ru_maxrss;
  if (r.exit_code != 0) return o;
  std::ifstream report_file(out / "run.json");
  const nlohmann::json report = nlohmann::json::parse(report_file);
  EXPECT_TRUE(report["complete"].get<bool>()) << name;
  o.reported_um = report["mechanics"]["max_penetration_um"].get<double>();
  o.seconds = report["wall_seconds"]["total"].get<double>();
  const std::string box_name = "cell" + std::to_string(kBoxLabel);
  for (const int f : mesh_frames(out)) {
    AuditFrame frame = read_mesh_frame(out, f);
    frame.bodies.push_back(audit_box(box));
    for (const PairSeparation& p : audit_frame(frame)) {
      if (p.a == box_name || p.b == box_name) o.audited_um = std::min(o.audited_um, p.distance_um);
    }
  }
  const std::vector<ContactCsvRow> rows = read_contacts_csv(out / "contacts.csv");
  for (const ContactCsvRow& row : rows) {
    if (row.frame == rows.back().frame) o.last_force_pn += row.total_force_pn;
  }
  std::printf(
      "%s: audited %.4f um, reported %.4f um, last frame's force %.6g pN, %.2f s, "
      "largest process so far %ld MB\n",
      name.c_str(), o.audited_um, o.reported_um, o.last_force_pn, o.seconds, o.max_rss_kb / 1024);
  return o;
}

struct Variant {
  std::string format;  ///< "box" (the exact shape), "obj", "stl-ascii", "stl-binary"
  int divisions;
};

// Each mesh variant holds as the exact box does, with the same force on it at the end (the
// same rows: face rows where the exact box has its faces' closest points, rim rows where GJK
// finds its edges).
void expect_holds(const std::string& what, const std::string& cell, const Box& box) {
  const Outcome exact = run_against(what + "-box", cell, box, "box", 0);
  for (const Variant& v :
       {Variant{"obj", 1}, Variant{"obj", 9}, Variant{"stl-binary", 1}, Variant{"stl-ascii", 9}}) {
    const std::string name =
        what + "-" + v.format + "-" + std::to_string(12 * v.divisions * v.divisions);
    const Outcome o = run_against(name, cell, box, v.format, v.divisions);
    EXPECT_GT(o.audited_um, -kTolerance) << name;
    EXPECT_LT(o.audited_um, 0.05) << name << ": no contact at all";
    EXPECT_LT(o.reported_um, kTolerance) << name;
    EXPECT_LT(o.max_rss_kb, 400 * 1024) << name;
    EXPECT_NEAR(o.last_force_pn, exact.last_force_pn, 1e-3 * exact.last_force_pn) << name;
  }
}

TEST(MeshObstacleRuns, ASpherePushedIntoAMeshBoxStaysOutside) {
  expect_holds("sphere", kSphereCell, kSphereBox);
}

TEST(MeshObstacleRuns, FilopodiaPressedOnAMeshBoxAndOverItsEdgeStayOutside) {
  expect_holds("filopodia", kFilopodiumCell, kFilopodiumBox);
}

}  // namespace
}  // namespace filosim::test
