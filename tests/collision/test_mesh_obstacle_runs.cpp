// Mesh obstacles hold in whole runs through the CLI (issue 22): a sphere pushed 1.1 µm into a
// box, and two filopodia pressed onto its top and over its edge, with the box given as OBJ or
// STL, coarse (12 faces) or fine (972), and as the exact box shape for reference; the sphere
// also into a curved mesh (1280 faces) and the sphere obstacle it approximates. Each run's
// exported meshes are audited against the obstacle (the box or mesh as a body of tetrahedra, by
// the independent interpenetration audit of tests/support; the sphere by its closed form): no
// point of a cell deeper in it than 0.02 µm, and the run's own report says the same. Before the
// fix the OBJ box diverged at the first contact (2e10 pN; 4.1 GB for the fine box), and the
// sphere obstacle's force spiked to 1e8 pN.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "app/process.h"
#include "box_mesh.h"
#include "oracle.h"
#include "pipeline/small_scene.h"
#include "support/run_outputs.h"
#include "test_shapes.h"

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

// Tetrahedra fanned from `centre` over the outward faces of a star-shaped solid, positively
// oriented: the solid as the audit's body.
AuditBody audit_solid(const std::vector<Face>& faces, const Vec3& centre) {
  AuditBody b;
  b.cell = kBoxLabel;
  b.nodes.resize(3, 1 + 3 * static_cast<Eigen::Index>(faces.size()));
  b.tets.resize(4, static_cast<Eigen::Index>(faces.size()));
  b.nodes.col(0) = centre;
  for (Eigen::Index k = 0; k < b.tets.cols(); ++k) {
    for (int i = 0; i < 3; ++i) b.nodes.col(1 + 3 * k + i) = faces[static_cast<std::size_t>(k)][i];
    b.tets.col(k) = Eigen::Vector4i(0, 1 + 3 * k, 2 + 3 * k, 3 + 3 * k);
  }
  return b;
}

struct Obstacle {
  std::string toml;         ///< the [[obstacle]] table's keys
  std::vector<Face> faces;  ///< written to obstacle.<ext> when `format` is a mesh one
  std::string format;       ///< "", "obj", "stl-ascii", "stl-binary"
  AuditBody solid;          ///< what the audit measures against
  /// Instead of `solid`, where set: the smallest signed distance of a frame's cells to it.
  std::function<double(const AuditFrame&)> distance;
};

Obstacle exact_box(const Box& box) {
  const std::vector<Face> surface = box_surface(box.lo, box.hi, 1);
  return {"shape = \"box\"\ncenter = " + toml_vector(0.5 * (box.lo + box.hi)) +
              "\nhalf_extents = " + toml_vector(0.5 * (box.hi - box.lo)) + "\n",
          {},
          "",
          audit_solid(surface, 0.5 * (box.lo + box.hi)),
          {}};
}

Obstacle mesh(const std::vector<Face>& faces, const std::string& format, const Vec3& centre) {
  const std::string file = format == "obj" ? "obstacle.obj" : "obstacle.stl";
  return {
      "shape = \"mesh\"\nfile = \"" + file + "\"\n", faces, format, audit_solid(faces, centre), {}};
}

struct Outcome {
  double audited_um = INFINITY;  ///< the deepest signed distance to the obstacle, all frames
  double reported_um = 0.0;      ///< run.json mechanics.max_penetration_um
  std::vector<double> force_pn;  ///< contacts.csv: per frame from 1, the total on the obstacle
  double seconds = 0.0;
  long max_rss_kb = 0;  ///< of the largest child so far
};

// Runs `cell` against `obstacle` and audits the frames against it.
Outcome run_against(const std::string& name, const std::string& cell, const Obstacle& obstacle) {
  const fs::path dir = fresh_folder("mesh-obstacle-" + name);
  if (!obstacle.format.empty()) {
    const std::string file = obstacle.format == "obj" ? "obstacle.obj" : "obstacle.stl";
    write_mesh_file(dir / file, obstacle.format, obstacle.faces);
  }
  const fs::path scene = write_text(dir, "scene.toml", scene_text(cell, obstacle.toml));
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
  const std::string solid_name = "cell" + std::to_string(kBoxLabel);
  for (const int f : mesh_frames(out)) {
    AuditFrame frame = read_mesh_frame(out, f);
    if (obstacle.distance) {
      o.audited_um = std::min(o.audited_um, obstacle.distance(frame));
      continue;
    }
    frame.bodies.push_back(obstacle.solid);
    for (const PairSeparation& p : audit_frame(frame)) {
      if (p.a == solid_name || p.b == solid_name) {
        o.audited_um = std::min(o.audited_um, p.distance_um);
      }
    }
  }
  for (const ContactCsvRow& row : read_contacts_csv(out / "contacts.csv")) {
    o.force_pn.resize(static_cast<std::size_t>(std::max<int>(row.frame, o.force_pn.size())));
    o.force_pn[static_cast<std::size_t>(row.frame - 1)] += row.total_force_pn;
  }
  std::string forces;
  for (const double f : o.force_pn) forces += " " + std::to_string(static_cast<long>(f));
  std::printf(
      "%s: audited %.4f um, reported %.4f um, force per frame [pN]%s, %.2f s, largest "
      "process so far %ld MB\n",
      name.c_str(), o.audited_um, o.reported_um, forces.c_str(), o.seconds, o.max_rss_kb / 1024);
  return o;
}

// Held, in sane memory, and pressed harder frame by frame: no spike of force. The first frame
// is left out of the order: a tip that meets the surface at the core's speed is stopped with a
// force that peaks for a few steps and falls back (lightened filopodia: 90 pN at the end of
// frame 1, the step of the peak, and 63 at the end of frame 2; with the floor whole the peak,
// 200 pN, falls one step after frame 1's end). It must still stay below the last frame's push.
void expect_held(const Outcome& o, const std::string& name) {
  EXPECT_GT(o.audited_um, -kTolerance) << name;
  EXPECT_LT(o.audited_um, 0.05) << name << ": no contact at all";
  EXPECT_LT(o.reported_um, kTolerance) << name;
  EXPECT_LT(o.max_rss_kb, 400 * 1024) << name;
  ASSERT_FALSE(o.force_pn.empty()) << name;
  for (std::size_t f = 2; f < o.force_pn.size(); ++f) {
    EXPECT_GE(o.force_pn[f], o.force_pn[f - 1]) << name << ", frame " << f + 1;
  }
  EXPECT_LT(o.force_pn.front(), o.force_pn.back()) << name << ", frame 1";
}

struct Variant {
  std::string format;  ///< "obj", "stl-ascii", "stl-binary"
  int divisions;       ///< n × n squares per side
};

// Each mesh variant holds as the exact box does, with the same force on it at the end (the
// same rows: face rows where the exact box has its faces' closest points, rim rows where GJK
// finds its edges).
void expect_holds(const std::string& what, const std::string& cell, const Box& box) {
  const Outcome exact = run_against(what + "-box", cell, exact_box(box));
  expect_held(exact, what + "-box");
  ASSERT_FALSE(exact.force_pn.empty());
  for (const Variant& v :
       {Variant{"obj", 1}, Variant{"obj", 9}, Variant{"stl-binary", 1}, Variant{"stl-ascii", 9}}) {
    const std::string name =
        what + "-" + v.format + "-" + std::to_string(12 * v.divisions * v.divisions);
    const Outcome o = run_against(
        name, cell,
        mesh(box_surface(box.lo, box.hi, v.divisions), v.format, 0.5 * (box.lo + box.hi)));
    expect_held(o, name);
    if (o.force_pn.empty()) continue;
    EXPECT_NEAR(o.force_pn.back(), exact.force_pn.back(), 1e-3 * exact.force_pn.back()) << name;
  }
}

TEST(MeshObstacleRuns, ASpherePushedIntoAMeshBoxStaysOutside) {
  expect_holds("sphere", kSphereCell, kSphereBox);
}

TEST(MeshObstacleRuns, FilopodiaPressedOnAMeshBoxAndOverItsEdgeStayOutside) {
  expect_holds("filopodia", kFilopodiumCell, kFilopodiumBox);
}

// A curved mesh, every edge a convex fold: a ball of radius 4 µm (a subdivided icosahedron of
// 1280 faces) with its top where the box's was; and the ball as a sphere obstacle.
TEST(MeshObstacleRuns, ASpherePushedIntoACurvedMeshStaysOutside) {
  const Vec3 centre(0, 0, -4);
  const filosim::test::TestBody ball = ellipsoid_body(3, Vec3::Constant(4.0), centre);
  std::vector<Face> faces;
  const Mat3Xi& t = ball.surface.triangles;
  for (Eigen::Index k = 0; k < t.cols(); ++k) {
    faces.push_back(
        {ball.positions.col(t(0, k)), ball.positions.col(t(1, k)), ball.positions.col(t(2, k))});
  }
  ASSERT_EQ(faces.size(), 1280u);
  const Outcome curved =
      run_against("sphere-curved-obj-1280", kSphereCell, mesh(faces, "obj", centre));
  expect_held(curved, "curved");
  // The ball itself, by GJK (its margin is its radius), audited by the closed form: the
  // distance of each boundary triangle of the cell from the centre, minus the radius.
  Obstacle ball_shape;
  ball_shape.toml = "shape = \"sphere\"\ncenter = " + toml_vector(centre) + "\nradius = \"4 um\"\n";
  ball_shape.distance = [&](const AuditFrame& frame) {
    double nearest = INFINITY;
    for (const AuditBody& b : frame.bodies) {
      const Mat3Xi t = boundary_triangles(b.tets);
      for (Eigen::Index k = 0; k < t.cols(); ++k) {
        const oracle::Triangle tri{b.nodes.col(t(0, k)), b.nodes.col(t(1, k)),
                                   b.nodes.col(t(2, k))};
        nearest = std::min(nearest, oracle::point_triangle(centre, tri).distance - 4.0);
      }
    }
    return nearest;
  };
  const Outcome exact = run_against("sphere-ball", kSphereCell, ball_shape);
  expect_held(exact, "ball");
  // The mesh is inscribed in the ball, its faces up to 0.02 µm inside: about the same force.
  ASSERT_FALSE(curved.force_pn.empty() || exact.force_pn.empty());
  EXPECT_NEAR(curved.force_pn.back(), exact.force_pn.back(), 0.03 * exact.force_pn.back());
}

}  // namespace
}  // namespace filosim::test
