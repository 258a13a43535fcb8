filosim_add_test_suite(collision
  SOURCES oracle.cpp test_shapes.cpp test_random_pairs.cpp test_degenerate.cpp
          test_filters_and_classes.cpp test_obstacles.cpp test_mesh_file.cpp
          test_bullet_user.cpp test_scene_proximity.cpp test_bullet_setup.cpp
          test_contact_vtk.cpp test_mesh_obstacles.cpp box_mesh.cpp test_bullet_file_check.cpp
          test_contact_set.cpp test_separation.cpp
  LIBS filosim::collision)

# A Bullet user's program built against the installed package only (consumer/): installs the
# build into a scratch prefix first, so it needs the whole build (label "install").
add_test(NAME collision.bullet_user_builds_against_installed_headers
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_work
                 -P ${PROJECT_SOURCE_DIR}/tests/install/install_and_build.cmake)
set_tests_properties(collision.bullet_user_builds_against_installed_headers PROPERTIES
                     LABELS install TIMEOUT 600)

# Mesh obstacles in whole runs through the CLI, audited from the exported meshes (label
# "scene": about 10 s).
filosim_add_test_suite(collision_runs
  SOURCES test_mesh_obstacle_runs.cpp box_mesh.cpp test_shapes.cpp oracle.cpp
  LIBS filosim_app_test_process filosim_pipeline_test_scenes filosim_scene_audit filosim::geometry
       ext::nlohmann_json
  LABELS scene)
add_dependencies(test_collision_runs filosim)
