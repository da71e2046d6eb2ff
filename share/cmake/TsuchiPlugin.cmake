# tsuchi_add_plugin(<name> SOURCES <files...> [NO_INSTALL] [OUTPUT_DIRECTORY dir])
# Builds libtsuchi_<name>.so, a Tsuchi plugin, and installs it into lib/tsuchi/plugins (where
# the loader looks beside libtsuchi.so). In Tsuchi's own build it goes to the build tree's
# plugin directory; in a project that found Tsuchi with find_package, to that project's build
# folder (use it with TSUCHI_PLUGIN_PATH, or install it into Tsuchi's prefix).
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
    if(TSUCHI_PLUGIN_OUTPUT_DIRECTORY)
      set(ARG_OUTPUT_DIRECTORY ${TSUCHI_PLUGIN_OUTPUT_DIRECTORY})
    else()
      set(ARG_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    endif()
  endif()
  if(NOT CMAKE_INSTALL_LIBDIR)
    include(GNUInstallDirs)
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

# tsuchi_add_law_test(<name> SOURCES <files...>)
# A GoogleTest of the law plugin <name> (built by tsuchi_add_plugin(<name> ...)), registered
# with CTest: it finds the plugin through TSUCHI_PLUGIN_PATH, set to the plugin's folder, and
# may use tsuchi/law_test.hpp (law_from_yaml, expect_passes_law_kit). Needs GoogleTest
# (Debian: libgtest-dev) and enable_testing() or include(CTest) in the project.
function(tsuchi_add_law_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "tsuchi_add_law_test(${name}): give SOURCES")
  endif()
  if(NOT TARGET GTest::gtest_main)
    find_package(GTest REQUIRED)
  endif()
  set(test test_${name})
  add_executable(${test} ${ARG_SOURCES})
  target_link_libraries(${test} PRIVATE tsuchi::core GTest::gtest_main)
  add_test(NAME ${name}.law_tests COMMAND ${test})
  set(environment "OMP_NUM_THREADS=1")
  if(TARGET tsuchi_${name})
    add_dependencies(${test} tsuchi_${name})
    list(APPEND environment "TSUCHI_PLUGIN_PATH=$<TARGET_FILE_DIR:tsuchi_${name}>")
  endif()
  set_tests_properties(${name}.law_tests PROPERTIES ENVIRONMENT "${environment}")
endfunction()
