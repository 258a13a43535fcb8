#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scene/loader.h"
#include "support/test_paths.h"

namespace filosim {
namespace {

const std::string kScenes = std::string(::filosim::test::source_dir()) + "/scenes";

TEST(SceneLoader, ReadsThePaperSceneInInternalUnits) {
  const Scene s = load_scene(kScenes + "/paper/two_cells.toml");
  EXPECT_EQ(s.info.name, "two interacting lung cancer cells");
  EXPECT_EQ(s.info.frames, 71);
  EXPECT_DOUBLE_EQ(s.info.time_step_s, 0.01);
  EXPECT_DOUBLE_EQ(s.info.frame_interval_s, 120.0);  // default "2 min"
  EXPECT_DOUBLE_EQ(s.info.domain_max_um.x(), 42.336);
  ASSERT_EQ(s.cells.size(), 2u);
  EXPECT_EQ(s.cells[0].name, "cell-1");
  EXPECT_EQ(s.cells[1].label, 2);
  EXPECT_DOUBLE_EQ(s.material("body").young_pa, 1e4);
  EXPECT_DOUBLE_EQ(s.material("filopodium").young_pa, 5e5);
  EXPECT_DOUBLE_EQ(s.material("body").density_mg_per_um3, 1e-9);
  EXPECT_DOUBLE_EQ(s.material("body").rayleigh_stiffness_s, 0.1);
  const CellSpec& c = s.cells[0];
  EXPECT_EQ(c.body.radii_um, Vec3(7, 5.5, 4));
  EXPECT_DOUBLE_EQ(c.body.roughness_amplitude_um, 0.6);
  EXPECT_DOUBLE_EQ(c.body.roughness_scale_um, 3.0);
  EXPECT_EQ(c.filopodia.count, 12);
  EXPECT_DOUBLE_EQ(c.filopodia.length_um.min, 1.0);
  EXPECT_DOUBLE_EQ(c.filopodia.length_um.max, 2.5);
  EXPECT_DOUBLE_EQ(c.filopodia.bend_rad.max, 40.0 * std::numbers::pi / 180.0);
  EXPECT_TRUE(c.filopodia.tip_force.present);
  EXPECT_DOUBLE_EQ(c.filopodia.tip_force.magnitude_pn.max, 200.0);
  EXPECT_EQ(c.filopodia.root, RootKind::clamped);
  EXPECT_DOUBLE_EQ(c.trajectory.core_radius_um, 0.3 * 4.0);
  EXPECT_TRUE(s.effects.collisions.body_body && s.effects.collisions.self);
  EXPECT_FALSE(s.effects.collisions.obstacle);
  EXPECT_TRUE(s.effects.tip_forces);  // resolved: the cells define tip forces
  EXPECT_TRUE(s.effects.optics.blur && s.effects.optics.readout_noise);
  EXPECT_TRUE(s.output.images);
  EXPECT_EQ(s.microscope.size, Vec3i(336, 275, 18));
  EXPECT_TRUE(s.warnings.empty());
}

const char* kMinimal = R"(format = 1
[scene]
seed = 3
frames = 2
steps_per_frame = 1
domain = { min = { value = [0, 0, 0], unit = "um" }, max = { value = [20, 20, 20], unit = "um" } }
[materials.soft]
young = "0.01 MPa"
poisson = 0.3
[[cell]]
material = "soft"
body = { shape = "sphere", center = ["10 um", "10 um", "10 um"], radius = "3000 nm" }
trajectory = { waypoints = [{ frame = 1, position = ["10.01 um", "10 um", "10 um"] }] }
[microscope]
voxel_size = ["0.5 um", "0.5 um", "1 um"]
)";

TEST(SceneLoader, FillsDefaultsAndAcceptsEveryVectorNotation) {
  const Scene s = parse_scene(kMinimal, "minimal.toml", ".");
  EXPECT_EQ(s.info.name, "minimal");  // the file stem
  EXPECT_EQ(s.info.domain_max_um, Vec3(20, 20, 20));
  EXPECT_DOUBLE_EQ(s.material("soft").young_pa, 1e4);
  EXPECT_EQ(s.cells[0].body.radii_um, Vec3(3, 3, 3));
  EXPECT_EQ(s.microscope.size, Vec3i(40, 40, 20));  // from the domain
  EXPECT_EQ(s.microscope.oversampling, Vec3i(2, 2, 8));
  EXPECT_FALSE(s.effects.tip_forces);
  EXPECT_FALSE(s.effects.collisions.any());
  EXPECT_FALSE(s.effects.optics.any());
  EXPECT_DOUBLE_EQ(s.solver.alarm_distance_um, 0.3);
  EXPECT_DOUBLE_EQ(s.solver.contact_distance_um, 0.01);
  EXPECT_EQ(s.solver.max_iterations, 1000);
  EXPECT_DOUBLE_EQ(s.solver.min_mass_ratio, 0.01);
  EXPECT_DOUBLE_EQ(s.solver.min_damping_ratio, 2.0);
  EXPECT_DOUBLE_EQ(s.solver.free_motion_tolerance, 1e-5);
  EXPECT_DOUBLE_EQ(s.solver.filopodium_min_damping_ratio, 2.0);
  EXPECT_DOUBLE_EQ(s.medium.viscosity_pa_s, 1e-3);  // water, Pa·s
  EXPECT_DOUBLE_EQ(s.texture.particles_per_um3, 1000.0);
  EXPECT_EQ(s.microscope.camera.bit_depth, 16);
  EXPECT_EQ(s.output.sequence, "01");
  EXPECT_TRUE(s.output.images && s.output.labels && s.output.previews);
  EXPECT_FALSE(s.output.meshes || s.output.phantom);
}

TEST(SceneLoader, WarnsAboutSettingsOfEffectsThatAreOff) {
  std::string text = kMinimal;
  text += "[microscope.camera]\ndark_current = 0.1\n[microscope.psf]\nnumerical_aperture = 1.0\n";
  const Scene s = parse_scene(text, "w.toml", ".");
  ASSERT_EQ(s.warnings.size(), 2u);
  EXPECT_NE(format_diagnostic(s.warnings[0]).find("blur is off"), std::string::npos)
      << format_diagnostic(s.warnings[0]);
  EXPECT_NE(format_diagnostic(s.warnings[1]).find("microscope.camera.dark_current"),
            std::string::npos)
      << format_diagnostic(s.warnings[1]);
  EXPECT_NE(format_diagnostic(s.warnings[1]).find("dark-current is off"), std::string::npos);
}

TEST(SceneLoader, ReadsTheMediumAndWarnsWhenNothingMovesInIt) {
  const Scene cp =
      parse_scene(std::string(kMinimal) + "[medium]\nviscosity = \"1.5 cP\"\n", "m.toml", ".");
  EXPECT_DOUBLE_EQ(cp.medium.viscosity_pa_s, 1.5e-3);
  const Scene off = parse_scene(std::string(kMinimal) +
                                    "[effects]\nfilopodia = false\n[medium]\nviscosity = "
                                    "\"2 mPa*s\"\n",
                                "m.toml", ".");
  ASSERT_EQ(off.warnings.size(), 1u);
  EXPECT_NE(format_diagnostic(off.warnings[0]).find("medium.viscosity"), std::string::npos)
      << format_diagnostic(off.warnings[0]);
}

TEST(SceneLoader, MechanicsOffNeedsNoStepsOrTrajectory) {
  const Scene s = parse_scene(R"(format = 1
[scene]
seed = 1
frames = 1
domain = { min = ["0 um", "0 um", "0 um"], max = ["10 um", "10 um", "10 um"] }
[effects]
mechanics = false
[materials.m]
young = "1 kPa"
poisson = 0.2
[[cell]]
material = "m"
body = { center = ["5 um", "5 um", "5 um"], radii = ["2 um", "3 um", "2 um"] }
[output]
images = false
)",
                              "static.toml", ".");
  EXPECT_FALSE(s.effects.mechanics);
  EXPECT_EQ(s.info.steps_per_frame, 0);
  EXPECT_EQ(total_steps(s), 0);
}

TEST(SceneLoader, MissingFileIsAnInputError) {
  EXPECT_THROW(load_scene("/nonexistent/scene.toml"), InputError);
}

}  // namespace
}  // namespace filosim
