filosim_add_test_suite(scene
  SOURCES test_loader.cpp test_malformed.cpp test_round_trip.cpp test_documentation.cpp
          test_suggest.cpp test_random_round_trip.cpp random_scene.cpp
  LIBS filosim::scene)
