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
    test_surface_extraction.cpp
    test_tet_locator.cpp
    test_tet_mesh_measures.cpp
    test_vtk_round_trip.cpp
  LIBS filosim::geometry filosim::io)
