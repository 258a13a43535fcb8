# Boost.Program_options (libboost-program-options-dev), for the CLI.
if(NOT TARGET ext::boost_program_options)
  find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
  add_library(ext::boost_program_options INTERFACE IMPORTED GLOBAL)
  target_link_libraries(ext::boost_program_options INTERFACE Boost::program_options)
endif()
