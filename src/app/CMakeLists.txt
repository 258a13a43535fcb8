add_executable(filosim main.cpp)
target_link_libraries(filosim PRIVATE filosim::common filosim_warnings)
install(TARGETS filosim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
