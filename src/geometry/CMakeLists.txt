filosim_add_module(geometry
  SOURCES
    aabb_tree.cpp
    base64_decoder.cpp
    body_shape.cpp
    build_geometry.cpp
    cell_body.cpp
    centerline.cpp
    clearance.cpp
    clearance_world.cpp
    closest_points.cpp
    filopodia_placement.cpp
    filopodium_builder.cpp
    gmsh_reader.cpp
    mesh_implicit.cpp
    mesh_import.cpp
    mesh_quality.cpp
    obstacle_distance.cpp
    surface_extraction.cpp
    surface_normals.cpp
    surface_sampling.cpp
    tet_locator.cpp
    tet_mesh_measures.cpp
    text_lines.cpp
    vtu_reader.cpp
    xml_scan.cpp
  PUBLIC_DEPS filosim::common filosim::scene
  PRIVATE_DEPS ext::cgal)
