filosim_add_test_suite(collision
  SOURCES oracle.cpp test_shapes.cpp test_random_pairs.cpp test_degenerate.cpp
          test_filters_and_classes.cpp test_obstacles.cpp test_mesh_file.cpp
          test_bullet_user.cpp test_scene_proximity.cpp test_bullet_setup.cpp
          test_contact_vtk.cpp
  LIBS filosim::collision)
