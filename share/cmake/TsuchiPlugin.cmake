# tsuchi_add_plugin(<name> SOURCES <files...>)
# Builds libtsuchi_<name>.so, a Tsuchi plugin, into the plugin directory that the loader
# searches (lib/tsuchi/plugins beside libtsuchi.so) and installs it there.
function(tsuchi_add_plugin name)
  cmake_parse_arguments(ARG "NO_INSTALL" "OUTPUT_DIRECTORY" "SOURCES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "tsuchi_add_plugin(${name}): give SOURCES")
  endif()
  set(target tsuchi_${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE tsuchi::core)
  if(TARGET tsuchi_warnings)
    target_link_libraries(${target} PRIVATE tsuchi_warnings)
  endif()
  if(NOT ARG_OUTPUT_DIRECTORY)
    set(ARG_OUTPUT_DIRECTORY ${TSUCHI_PLUGIN_OUTPUT_DIRECTORY})
  endif()
  set_target_properties(${target} PROPERTIES
    PREFIX "lib"
    LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIRECTORY}
    CXX_VISIBILITY_PRESET hidden
    INSTALL_RPATH "$ORIGIN/../..")
  if(NOT ARG_NO_INSTALL)
    install(TARGETS ${target} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/tsuchi/plugins)
  endif()
endfunction()
