filosim_add_module(collision
  SOURCES broadphase.cpp bullet_file.cpp capsule_chain.cpp contact.cpp contact_vtk.cpp
          directional_depth.cpp exact_pairs.cpp gjk_pairs.cpp gjk_query.cpp mesh_file.cpp
          narrowphase.cpp obstacle_set.cpp pair_geometry.cpp plane_pairs.cpp primitive_tree.cpp
          proximity_component.cpp proximity_layer.cpp scene_obstacles.cpp scene_proximity.cpp
  PUBLIC_DEPS filosim::common filosim::scene filosim::geometry ext::bullet)
