add_executable(filosim main.cpp)
target_link_libraries(filosim PRIVATE filosim::pipeline filosim::scene filosim::common
                      ext::boost_program_options filosim_warnings)
install(TARGETS filosim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
