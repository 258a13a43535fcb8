# Small scenes for whole-run tests (also used by tests/app).
add_library(filosim_pipeline_test_scenes STATIC small_scene.cpp)
target_include_directories(filosim_pipeline_test_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)

filosim_add_test_suite(pipeline
  SOURCES test_stage_plan.cpp test_output_folder.cpp
  LIBS filosim::pipeline filosim::scene)

# Whole runs of small scenes: the stage list, the output files read back (also by Python's
# tifffile, an independent reader), run.json, steps.csv, determinism over thread counts.
filosim_add_test_suite(pipeline_runs
  SOURCES run_outputs.cpp test_stages.cpp test_independent_reader.cpp test_ground_truth.cpp
          test_run_report.cpp
  LIBS filosim::pipeline filosim::scene filosim::io filosim_pipeline_test_scenes
       ext::nlohmann_json
  LABELS scene
  TIMEOUT 600)
target_compile_definitions(test_pipeline_runs PRIVATE
  FILOSIM_SYSTEM_PYTHON="/usr/bin/python3"
  FILOSIM_OUTPUT_CHECKER="${CMAKE_CURRENT_SOURCE_DIR}/check_outputs.py")
