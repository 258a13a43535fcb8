// Malformed scenes, table driven: each case edits one line of a valid base scene (or appends
// lines) and names the line, the key path and a part of the message the error must carry.
#include <gtest/gtest.h>

#include <sstream>
#include <vector>

#include "scene/loader.h"

namespace filosim {
namespace {

// Line numbers matter: the cases below refer to them.
const std::vector<std::string> kBase = {
    /* 1 */ "format = 1",
    /* 2 */ "[scene]",
    /* 3 */ "seed = 1",
    /* 4 */ "frames = 3",
    /* 5 */ "steps_per_frame = 2",
    /* 6 */
    "domain = { min = [\"0 um\", \"0 um\", \"0 um\"], max = [\"20 um\", \"20 um\", \"20 um\"] }",
    /* 7 */ "[materials.soft]",
    /* 8 */ "young = \"10 kPa\"",
    /* 9 */ "poisson = 0.45",
    /* 10 */ "[[cell]]",
    /* 11 */ "material = \"soft\"",
    /* 12 */
    "body = { center = [\"10 um\", \"10 um\", \"10 um\"], radii = [\"3 um\", \"3 um\", \"2 um\"] }",
    /* 13 */
    "trajectory = { waypoints = [{ frame = 2, position = [\"10.1 um\", \"10 um\", \"10 um\"] }] }",
    /* 14 */ "[microscope]",
    /* 15 */ "voxel_size = [\"0.5 um\", \"0.5 um\", \"1 um\"]",
};

struct Case {
  const char* name;
  int line_to_replace;  ///< 0: none
  const char* replacement;
  const char* appended;  ///< lines added at the end
  int expected_line;
  const char* expected_key;
  const char* expected_message;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::string build(const Case& c) {
  std::ostringstream out;
  for (std::size_t i = 0; i < kBase.size(); ++i) {
    out << (static_cast<int>(i) + 1 == c.line_to_replace ? c.replacement : kBase[i]) << "\n";
  }
  out << c.appended;
  return out.str();
}

const Case kCases[] = {
    {"unknown_top_key", 1, "format = 1\ncolour = \"red\"", "", 2, "colour", "unknown key"},
    {"unknown_key_in_table", 0, "", "colour = \"red\"\n", 16, "microscope.colour", "unknown key"},
    {"misspelt_key_suggests", 9, "poison = 0.45", "", 9, "materials.soft.poison",
     "did you mean `poisson`?"},
    {"missing_poisson", 9, "density = \"1000 kg/m^3\"", "", 7, "materials.soft.poisson",
     "required key is missing"},
    {"wrong_dimension", 8, "young = \"10 um\"", "", 8, "materials.soft.young",
     "'um' is a unit of length, not of pressure"},
    {"bare_number_for_quantity", 8, "young = 10000", "", 8, "materials.soft.young",
     "quantities carry units"},
    {"unknown_unit", 8, "young = \"10 kpsi\"", "", 8, "materials.soft.young", "unknown unit"},
    {"poisson_out_of_range", 9, "poisson = 0.5", "", 9, "materials.soft.poisson",
     "must be in (-1, 0.5)"},
    {"nan_value", 9, "poisson = nan", "", 9, "materials.soft.poisson", "finite number"},
    {"inf_quantity", 8, "young = \"inf Pa\"", "", 8, "materials.soft.young", "not finite"},
    {"negative_young", 8, "young = \"-3 kPa\"", "", 8, "materials.soft.young", "must be > 0"},
    {"negative_viscosity", 0, "", "[medium]\nviscosity = \"-1 mPa*s\"\n", 17, "medium.viscosity",
     "must be >= 0"},
    {"viscosity_as_pressure", 0, "", "[medium]\nviscosity = \"1 Pa\"\n", 17, "medium.viscosity",
     "'Pa' is a unit of pressure, not of viscosity"},
    {"negative_damping_ratio", 0, "", "[solver]\nmin_damping_ratio = -1\n", 17,
     "solver.min_damping_ratio", "must be >= 0"},
    {"free_motion_tolerance_one", 0, "", "[solver]\nfree_motion_tolerance = 1\n", 17,
     "solver.free_motion_tolerance", "must be below 1"},
    {"free_motion_tolerance_zero", 0, "", "[solver]\nfree_motion_tolerance = 0\n", 17,
     "solver.free_motion_tolerance", "must be > 0"},
    {"missing_seed", 3, "name = \"x\"", "", 2, "scene.seed", "required key is missing"},
    {"frames_zero", 4, "frames = 0", "", 4, "scene.frames", "must be an integer >= 1"},
    {"frames_not_integer", 4, "frames = 2.5", "", 4, "scene.frames", "expected an integer"},
    {"domain_inverted", 6,
     "domain = { min = [\"0 um\", \"0 um\", \"0 um\"], max = [\"20 um\", \"-1 um\", \"20 um\"] }",
     "", 6, "scene.domain.max", "must exceed domain.min"},
    {"vector_wrong_length", 15, "voxel_size = [\"0.5 um\", \"0.5 um\"]", "", 15,
     "microscope.voxel_size", "3 components"},
    {"vector_component_wrong_unit", 15, "voxel_size = [\"0.5 um\", \"0.5 s\", \"1 um\"]", "", 15,
     "microscope.voxel_size", "component 2"},
    {"vector_table_bad_unit", 15, "voxel_size = { value = [1, 1, 1], unit = \"kg\" }", "", 15,
     "microscope.voxel_size", "not a unit of length"},
    {"undefined_material", 11, "material = \"sofft\"", "", 11, "cell[1].material",
     "did you mean \"soft\"?"},
    {"unknown_body_key", 12,
     "body = { center = [\"10 um\", \"10 um\", \"10 um\"], raddi = [\"3 um\", \"3 um\", \"2 um\"] "
     "}",
     "", 12, "cell[1].body.raddi", "did you mean `radii`?"},
    {"body_without_radii", 12, "body = { center = [\"10 um\", \"10 um\", \"10 um\"] }", "", 12,
     "cell[1].body.radii", "required key is missing"},
    {"unknown_shape", 12,
     "body = { shape = \"cube\", center = [\"10 um\", \"10 um\", \"10 um\"], radius = \"3 um\" }",
     "", 12, "cell[1].body.shape", "expected \"ellipsoid\", \"sphere\" or \"mesh\""},
    {"sphere_with_unequal_radii", 12,
     "body = { shape = \"sphere\", center = [\"10 um\", \"10 um\", \"10 um\"], radii = [\"3 um\", "
     "\"2 um\", \"3 um\"] }",
     "", 12, "cell[1].body.radii", "must be equal"},
    {"cell_outside_domain", 12,
     "body = { center = [\"30 um\", \"10 um\", \"10 um\"], radii = [\"3 um\", \"3 um\", \"2 um\"] "
     "}",
     "", 12, "cell[1].body.center", "outside the domain"},
    {"trajectory_too_fast", 13,
     "trajectory = { waypoints = [{ frame = 1, position = [\"11 um\", \"10 um\", \"10 um\"] }] }",
     "", 13, "cell[1].trajectory.waypoints", "above max_shift_per_step"},
    {"waypoint_frames_not_increasing", 13,
     "trajectory = { waypoints = [{ frame = 2, position = [\"10 um\", \"10 um\", \"10 um\"] }, { "
     "frame = 1, position = [\"10 um\", \"10 um\", \"10 um\"] }] }",
     "", 13, "cell[1].trajectory.waypoints", "must increase"},
    {"missing_trajectory_with_mechanics", 13, "name = \"c\"", "", 10, "cell[1].trajectory",
     "required key is missing"},
    {"duplicate_cell_name", 11, "material = \"soft\"\nname = \"a\"",
     "[[cell]]\nname = \"a\"\nmaterial = \"soft\"\nbody = { center = [\"4 um\", \"4 um\", \"4 "
     "um\"], "
     "radius = \"1 um\" }\ntrajectory = { waypoints = [{ frame = 2, position = [\"4 um\", \"4 "
     "um\", "
     "\"4 um\"] }] }\n",
     18, "cell[2].name", "already used by cell[1]"},
    {"filopodia_without_length", 0, "",
     "[cell.filopodia]\ncount = 3\nmaterial = \"soft\"\nradius = \"0.1 um\"\n", 16,
     "cell[1].filopodia.length", "required key is missing"},
    {"range_reversed", 0, "",
     "[cell.filopodia]\ncount = 3\nmaterial = \"soft\"\nradius = \"0.1 um\"\nlength = [\"2 um\", "
     "\"1 um\"]\n",
     20, "cell[1].filopodia.length", "min > max"},
    {"tip_force_without_magnitude", 0, "",
     "[cell.filopodia]\ncount = 1\nmaterial = \"soft\"\nradius = \"0.1 um\"\nlength = \"1 um\"\n"
     "tip_force = { direction = \"tangent\" }\n",
     21, "cell[1].filopodia.tip_force.magnitude", "required key is missing"},
    {"tip_direction_typo", 0, "",
     "[cell.filopodia]\ncount = 1\nmaterial = \"soft\"\nradius = \"0.1 um\"\nlength = \"1 um\"\n"
     "tip_force = { magnitude = \"100 pN\", direction = \"lateal\" }\n",
     21, "cell[1].filopodia.tip_force.direction", "did you mean \"lateral\"?"},
    {"unknown_collision_class", 0, "", "[effects]\ncollisions = [\"body-bodyy\"]\n", 17,
     "effects.collisions", "did you mean \"body-body\"?"},
    {"bit_depth", 0, "", "[microscope.camera]\nbit_depth = 10\n", 17, "microscope.camera.bit_depth",
     "must be 8, 12 or 16"},
    {"alarm_below_contact", 0, "", "[solver]\nalarm_distance = \"0.005 um\"\n", 17,
     "solver.alarm_distance", "must exceed contact_distance"},
    {"psf_file_missing", 0, "",
     "[effects]\noptics = [\"blur\"]\n[microscope.psf]\nmodel = \"file\"\nfile = \"nope.tif\"\n"
     "voxel_size = [\"0.1 um\", \"0.1 um\", \"0.1 um\"]\n",
     20, "microscope.psf.file", "no such file"},
    {"images_without_voxel_size", 15, "", "", 14, "microscope.voxel_size",
     "output.images needs the microscope's voxel size"},
    {"obstacle_key_of_other_shape", 0, "",
     "[[obstacle]]\nshape = \"plane\"\npoint = [\"0 um\", \"0 um\", \"0 um\"]\nnormal = [0, 0, 1]\n"
     "radius = \"2 um\"\n",
     20, "obstacle[1].radius", "does not apply to shape = \"plane\""},
    {"unknown_engine", 0, "", "[solver]\nengine = \"soft\"\n", 17, "solver.engine", "expected"},
    {"wrong_format_version", 1, "format = 2", "", 1, "format", "version 1"},
    {"toml_syntax_error", 0, "", "[scene\n", 16, "", "TOML syntax error"},
};

class MalformedScene : public ::testing::TestWithParam<Case> {};

TEST_P(MalformedScene, IsRejectedWithLineAndKeyPath) {
  const Case& c = GetParam();
  const std::string text = build(c);
  try {
    parse_scene(text, "bad.toml", ".");
    FAIL() << "accepted:\n" << text;
  } catch (const InputError& e) {
    bool found = false;
    for (const Diagnostic& d : e.diagnostics()) {
      if (d.where.key_path == c.expected_key &&
          format_diagnostic(d).find(c.expected_message) != std::string::npos) {
        found = true;
        EXPECT_EQ(d.where.line, c.expected_line) << format_diagnostic(d);
        EXPECT_GT(d.where.column, 0) << format_diagnostic(d);
        EXPECT_EQ(d.where.file, "bad.toml");
      }
    }
    EXPECT_TRUE(found) << "expected " << c.expected_key << ": ..." << c.expected_message
                       << "\ngot:\n"
                       << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, MalformedScene, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(MalformedScene, AllErrorsAreCollectedNotJustTheFirst) {
  Case c{"", 9, "poisson = 0.7\nyoung2 = 1", "[microscope.camera]\nbit_depth = 3\n", 0, "", ""};
  try {
    parse_scene(build(c), "bad.toml", ".");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_GE(e.diagnostics().size(), 3u) << e.what();
  }
}

}  // namespace
}  // namespace filosim
