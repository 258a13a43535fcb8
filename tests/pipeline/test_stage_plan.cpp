// A run builds exactly the stages its scene calls for.
#include <gtest/gtest.h>

#include "pipeline/stage_plan.h"
#include "scene/loader.h"
#include "support/test_paths.h"

namespace filosim {
namespace {

const std::string kScene =
    std::string(::filosim::test::source_dir()) + "/scenes/paper/two_cells.toml";

std::vector<std::string> plan_with(const std::function<void(Scene&)>& edit) {
  Scene s = load_scene(kScene);
  edit(s);
  return plan_stages(s);
}

TEST(StagePlan, ThePaperSceneBuildsEveryStageItCallsFor) {
  const auto plan = plan_with([](Scene&) {});
  const std::vector<std::string> expected = {"geometry",
                                             "mechanics.dynamics",
                                             "mechanics.detection",
                                             "mechanics.response",
                                             "texture",
                                             "phantom",
                                             "optics.blur",
                                             "optics.illumination",
                                             "optics.camera",
                                             "output.images",
                                             "output.labels",
                                             "output.previews"};
  EXPECT_EQ(plan, expected);
}

TEST(StagePlan, NoCollisionsMeansNoDetection) {
  const auto plan = plan_with([](Scene& s) { s.effects.collisions = {}; });
  EXPECT_FALSE(plans(plan, "mechanics.detection"));
  EXPECT_TRUE(plans(plan, "mechanics.response"));  // the roots still need rows
}

TEST(StagePlan, NoCollisionsAndNoFilopodiaMeansNoConstraintLayer) {
  const auto plan = plan_with([](Scene& s) {
    s.effects.collisions = {};
    s.effects.filopodia = false;
  });
  EXPECT_FALSE(plans(plan, "mechanics.detection"));
  EXPECT_FALSE(plans(plan, "mechanics.response"));
  EXPECT_TRUE(plans(plan, "mechanics.dynamics"));
}

TEST(StagePlan, MechanicsOffBuildsNoMechanics) {
  const auto plan = plan_with([](Scene& s) { s.effects.mechanics = false; });
  for (const auto& stage : plan) EXPECT_NE(stage.rfind("mechanics", 0), 0u) << stage;
}

TEST(StagePlan, OpticsStagesFollowTheirEffects) {
  const auto plan = plan_with([](Scene& s) { s.effects.optics = {}; });
  EXPECT_FALSE(plans(plan, "optics.blur"));
  EXPECT_FALSE(plans(plan, "optics.illumination"));
  EXPECT_TRUE(plans(plan, "optics.camera"));  // grey levels are always made for images
}

TEST(StagePlan, NoImagesMeansNoTextureOrOptics) {
  const auto plan = plan_with([](Scene& s) { s.output.images = false; });
  for (const char* absent : {"texture", "phantom", "optics.blur", "optics.illumination",
                             "optics.camera", "output.images"}) {
    EXPECT_FALSE(plans(plan, absent)) << absent;
  }
  EXPECT_TRUE(plans(plan, "output.previews"));  // masks can still be previewed
}

TEST(StagePlan, TextureOffAndOnlyLabels) {
  const auto plan = plan_with([](Scene& s) {
    s.effects.texture = false;
    s.output.images = false;
    s.output.previews = false;
  });
  const std::vector<std::string> expected = {"geometry", "mechanics.dynamics",
                                             "mechanics.detection", "mechanics.response",
                                             "output.labels"};
  EXPECT_EQ(plan, expected);
}

TEST(StagePlan, OptionalOutputs) {
  const auto plan = plan_with([](Scene& s) {
    s.output.meshes = true;
    s.output.phantom = true;
  });
  EXPECT_TRUE(plans(plan, "output.meshes"));
  EXPECT_TRUE(plans(plan, "output.phantom"));
}

}  // namespace
}  // namespace filosim
