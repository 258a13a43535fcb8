filosim_add_module(sim SOURCES tip_force_schedule.cpp trajectory.cpp PUBLIC_DEPS
                       filosim::geometry filosim::scene filosim::common)
