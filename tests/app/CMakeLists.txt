# The filosim executable, run as a user runs it. test_app: help, version and bad input (no
# geometry is built); test_app_runs: small scenes run end to end ("scene").
add_library(filosim_app_test_process STATIC process.cpp)
target_link_libraries(filosim_app_test_process PUBLIC filosim_test_support)

filosim_add_test_suite(app
  SOURCES test_cli.cpp
  LIBS filosim_app_test_process filosim_pipeline_test_scenes filosim::common)
filosim_add_test_suite(app_scene_checks
  SOURCES test_scene_checks.cpp
  LIBS filosim_app_test_process filosim_pipeline_test_scenes ext::nlohmann_json)
filosim_add_test_suite(app_runs
  SOURCES test_runs.cpp test_ground_truth_runs.cpp test_interrupted_runs.cpp
          test_output_failures.cpp test_resumed_runs.cpp
  LIBS filosim_app_test_process filosim_pipeline_test_scenes filosim::scene filosim::io
       ext::nlohmann_json
  LABELS scene)
add_dependencies(test_app filosim)
add_dependencies(test_app_scene_checks filosim)
add_dependencies(test_app_runs filosim)
