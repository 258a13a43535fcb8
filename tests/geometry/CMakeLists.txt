filosim_add_test_suite(geometry
  SOURCES test_closest_points.cpp
  LIBS filosim::geometry)
