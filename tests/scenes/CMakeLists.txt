# The interpenetration audit against closed forms, and cuts of the paper scenes run through the
# CLI then audited (label "scene": the cuts take a minute or two each).
filosim_add_test_suite(scenes SOURCES test_scene_audit.cpp test_paper_scenes.cpp scene_cut.cpp
  LIBS filosim_scene_audit filosim::io ext::tomlplusplus
  LABELS scene TIMEOUT 400)
# The cuts run the CLI.
add_dependencies(test_scenes filosim)
# The same checks on any run's output folder, for tools/bench/paper_runs (not a test).
add_executable(audit_output audit_output.cpp)
target_link_libraries(audit_output PRIVATE filosim_scene_audit filosim_test_support
                      filosim_warnings)
