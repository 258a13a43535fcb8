# filosim_add_module(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
#
# One library target per folder of src/ (docs/architecture.md, "Modules"): filosim_<name>, aliased
# filosim::<name>. Headers are included as "<name>/<file>.h" from src/ in the build tree and
# from include/filosim/ once installed (where consumers may also write <filosim/<name>/...>);
# the folder's headers are installed with the library.
function(filosim_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target filosim_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(filosim::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME filosim_${name})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/filosim>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS}
                        $<BUILD_INTERFACE:filosim_warnings>)
  install(TARGETS ${target} EXPORT filosimTargets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/filosim/${name}
          FILES_MATCHING PATTERN "*.h" PATTERN "internal" EXCLUDE)
endfunction()
