# The rigid baseline: body shapes and mass, the capsule chain against the beam, rigid bodies that
# never deform, and (label "scene") the rigid engine through the CLI on every paper and example
# scene, two rigid cells driven into each other, filosim compare on a small scene.
filosim_add_test_suite(rigid
  SOURCES test_body_shape.cpp test_capsule_chain.cpp test_rigid_bodies.cpp
  LIBS filosim::rigid filosim::geometry filosim::scene)

filosim_add_test_suite(rigid_runs
  SOURCES test_rigid_runs.cpp ../scenes/scene_cut.cpp
  LIBS filosim_scene_audit filosim::io ext::tomlplusplus ext::nlohmann_json
  LABELS scene TIMEOUT 600)
add_dependencies(test_rigid_runs filosim)
target_include_directories(test_rigid_runs PRIVATE ${PROJECT_SOURCE_DIR}/tests/scenes)
