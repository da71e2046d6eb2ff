cmake_minimum_required(VERSION 3.22)
project(Tsuchi VERSION 0.1.0 DESCRIPTION "Plugin-based material point method for geomechanics"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TSUCHI_WERROR "Treat compiler warnings as errors (CI builds)" OFF)
option(TSUCHI_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TSUCHI_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(TSUCHI_FUZZ "Build the libFuzzer target tests/fuzz (clang; with TSUCHI_SANITIZE)" OFF)

# One layout for the build tree and the install tree: bin/tsuchi, lib/libtsuchi.so,
# lib/tsuchi/plugins/libtsuchi_<name>.so. The loader finds plugins beside libtsuchi.
include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(TSUCHI_PLUGIN_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/tsuchi/plugins)

find_package(OpenMP REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)

add_library(tsuchi_warnings INTERFACE)
# -Wno-restrict: GCC 12 reports false -Wrestrict positives inside std::string's operator+
# at -O2 and above (GCC bug 105329).
target_compile_options(tsuchi_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
                       $<$<BOOL:${TSUCHI_WERROR}>:-Werror>)
# No errno from the math library (nothing reads it): std::sqrt becomes one instruction and
# loops over it vectorise. Values are unchanged (IEEE square roots either way).
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-fno-math-errno>)
# C and C++ only: the test UMATs are Fortran (gfortran), and one process must not hold two
# compilers' sanitizer runtimes.
if(TSUCHI_SANITIZE)
  # -fno-sanitize-recover: an undefined-behaviour report fails the test that made it
  add_compile_options($<$<COMPILE_LANGUAGE:C,CXX>:-fsanitize=address,undefined>
                      $<$<COMPILE_LANGUAGE:C,CXX>:-fno-sanitize-recover=undefined>
                      $<$<COMPILE_LANGUAGE:C,CXX>:-fno-omit-frame-pointer>)
  add_link_options($<$<LINK_LANGUAGE:C,CXX>:-fsanitize=address,undefined>
                   $<$<LINK_LANGUAGE:C,CXX>:-fno-sanitize-recover=undefined>)
endif()
if(TSUCHI_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TSUCHI_FUZZ needs clang (libFuzzer): CC=clang CXX=clang++ cmake ...")
  endif()
  # coverage for libFuzzer, in every C++ target
  add_compile_options($<$<COMPILE_LANGUAGE:C,CXX>:-fsanitize=fuzzer-no-link>)
endif()

if(TSUCHI_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
endif()
# tsuchi_add_plugin_test(<plugin> SOURCES ...): a plugin's own GoogleTest, in its folder.
function(tsuchi_add_plugin_test name)
  if(NOT TSUCHI_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  add_executable(test_plugin_${name} ${ARG_SOURCES})
  target_link_libraries(test_plugin_${name} PRIVATE tsuchi::core tsuchi_test_support
                        tsuchi_warnings GTest::gtest_main)
  add_dependencies(test_plugin_${name} tsuchi_${name})
  gtest_discover_tests(test_plugin_${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT
                       "OMP_NUM_THREADS=1" LABELS fast)
endfunction()

add_subdirectory(core)
if(TSUCHI_BUILD_TESTS)
  add_subdirectory(tests/support)
endif()
include(share/cmake/TsuchiPlugin.cmake)
add_subdirectory(plugins)
add_subdirectory(apps)
if(TSUCHI_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(TSUCHI_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# The CMake package for out-of-tree plugins: find_package(Tsuchi) after `cmake --install`.
include(CMakePackageConfigHelpers)
set(TSUCHI_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Tsuchi)
install(EXPORT TsuchiTargets NAMESPACE tsuchi:: DESTINATION ${TSUCHI_CMAKE_DIR})
configure_package_config_file(share/cmake/TsuchiConfig.cmake.in
  ${PROJECT_BINARY_DIR}/TsuchiConfig.cmake INSTALL_DESTINATION ${TSUCHI_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/TsuchiConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/TsuchiConfig.cmake ${PROJECT_BINARY_DIR}/TsuchiConfigVersion.cmake
  share/cmake/TsuchiPlugin.cmake DESTINATION ${TSUCHI_CMAKE_DIR})
install(DIRECTORY share/plots DESTINATION ${CMAKE_INSTALL_DATADIR}/tsuchi
  FILES_MATCHING PATTERN "*.py")
# `tsuchi new-law`'s template project
install(DIRECTORY share/templates DESTINATION ${CMAKE_INSTALL_DATADIR}/tsuchi)
# The element-test files, the examples' YAML files and the shipped scenarios, to run and to
# copy from: <prefix>/share/tsuchi/element_tests, examples/<example>, scenarios/<group>.
install(DIRECTORY share/element_tests share/examples share/scenarios
  DESTINATION ${CMAKE_INSTALL_DATADIR}/tsuchi FILES_MATCHING PATTERN "*.yaml")

# The Python package `tsuchi` (share/python/tsuchi: reads result folders with numpy and h5py)
# into a site directory of python3 under the prefix, so that `import tsuchi` works after
# `cmake --install` (Debian, prefix /usr/local: lib/python3.11/dist-packages); for a prefix
# python3 does not search, the standard lib/pythonX.Y/site-packages, to put on PYTHONPATH.
# -DTSUCHI_PYTHON_INSTALL_DIR=DIR (relative to the prefix) chooses another. A copy goes to
# share/tsuchi/python beside the plot scripts, which import it from there in any prefix.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  # the python3 the plot scripts, the app and the tests run (not one a PATH puts first)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "python3 whose site directory gets tsuchi")
endif()
find_package(Python3 COMPONENTS Interpreter)
if(NOT DEFINED TSUCHI_PYTHON_INSTALL_DIR)
  set(TSUCHI_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/tsuchi/python)
  if(Python3_Interpreter_FOUND)
    execute_process(COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/share/cmake/python_site_dir.py
                            ${CMAKE_INSTALL_PREFIX}
                    OUTPUT_VARIABLE site OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE failed)
    if(NOT failed AND site)
      set(TSUCHI_PYTHON_INSTALL_DIR ${site})
    endif()
  endif()
endif()
message(STATUS "Python package tsuchi installs into <prefix>/${TSUCHI_PYTHON_INSTALL_DIR}")
set(python_dirs ${TSUCHI_PYTHON_INSTALL_DIR} ${CMAKE_INSTALL_DATADIR}/tsuchi/python)
list(REMOVE_DUPLICATES python_dirs)
foreach(dir IN LISTS python_dirs)
  install(DIRECTORY share/python/tsuchi DESTINATION ${dir}
    FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
endforeach()
