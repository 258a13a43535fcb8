filosim_add_test_suite(geometry
  SOURCES
    clearance_oracle.cpp
    mesh_checks.cpp
    small_meshes.cpp
    test_aabb_tree.cpp
    test_body_shape.cpp
    test_build_geometry.cpp
    test_centerline.cpp
    test_clearance.cpp
    test_closest_points.cpp
    test_mesh_implicit.cpp
    test_mesh_import.cpp
    test_obstacle_distance.cpp
    test_surface_extraction.cpp
    test_tet_locator.cpp
    test_tet_mesh_measures.cpp
    test_vtk_round_trip.cpp
  LIBS filosim::geometry filosim::io)

# The paper's cells at 0.5 µm and its scene for several seeds: tens of seconds.
filosim_add_test_suite(geometry_heavy
  SOURCES heavy/test_paper_geometry.cpp clearance_oracle.cpp mesh_checks.cpp
  LIBS filosim::geometry
  LABELS heavy
  TIMEOUT 900)
