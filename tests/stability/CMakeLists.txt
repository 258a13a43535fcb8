# Hard cases (scenes/hard/) run end to end through the CLI and audited from their exported
# meshes (label "scene": about half a minute in all).
filosim_add_test_suite(stability
  SOURCES test_hard_cases.cpp
  LIBS filosim_app_test_process filosim_pipeline_test_scenes filosim_scene_audit filosim::scene
       ext::nlohmann_json
  LABELS scene TIMEOUT 900)
add_dependencies(test_stability filosim)
