# The interpenetration audit against closed forms (label "scene").
filosim_add_test_suite(scenes SOURCES test_scene_audit.cpp
  LIBS filosim_scene_audit filosim::io
  LABELS scene)
