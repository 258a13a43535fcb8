# Public headers here (installed); internal/ holds the machinery behind them (not installed).
filosim_add_module(collision
  SOURCES bullet_file.cpp contact.cpp contact_set.cpp contact_vtk.cpp directional_depth.cpp
          mesh_file.cpp internal/bullet_blocks.cpp internal/bullet_checked_file.cpp
          internal/bullet_file_check.cpp internal/bullet_mesh_check.cpp internal/bullet_shape_check.cpp
          proximity_layer.cpp scene_proximity.cpp start_clearance.cpp
          internal/broadphase.cpp internal/capsule_chain.cpp internal/coplanar_rows.cpp
          internal/exact_pairs.cpp internal/gjk_pairs.cpp internal/gjk_query.cpp
          internal/narrowphase.cpp internal/nearest_pairs.cpp internal/obstacle_set.cpp internal/pair_geometry.cpp
          internal/plane_pairs.cpp internal/primitive_tree.cpp internal/proximity_component.cpp
          internal/scene_obstacles.cpp internal/separation.cpp
  PUBLIC_DEPS filosim::common filosim::scene filosim::geometry ext::bullet
  PRIVATE_DEPS ext::tbb)
