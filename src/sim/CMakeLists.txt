filosim_add_module(sim
  SOURCES contact_rows.cpp deferred_rows.cpp mechanical_model.cpp motion_guard.cpp relaxation.cpp
          root_attachment.cpp simulation.cpp step_record.cpp tip_force_schedule.cpp
          trajectory.cpp
  PUBLIC_DEPS filosim::mechanics filosim::collision filosim::geometry filosim::scene
              filosim::common
  PRIVATE_DEPS ext::tbb)
