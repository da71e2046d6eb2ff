add_library(tsuchi SHARED
  src/binning.cpp
  src/checkpoint.cpp
  src/constraints.cpp
  src/elasticity.cpp
  src/element_test.cpp
  src/expression.cpp
  src/g2p.cpp
  src/grid_update.cpp
  src/json_schema.cpp
  src/law_check.cpp
  src/memory.cpp
  src/node_set.cpp
  src/output.cpp
  src/p2g.cpp
  src/registry.cpp
  src/rigid_body.cpp
  src/scenario.cpp
  src/scenario_schema.cpp
  src/shared_library.cpp
  src/schema.cpp
  src/shape_functions.cpp
  src/simulation.cpp
  src/solver.cpp
  src/solver_conditions.cpp
  src/stress_update.cpp
  src/time_function.cpp
  src/velocity_fields.cpp
  src/yaml_reader.cpp)
add_library(tsuchi::core ALIAS tsuchi)
target_include_directories(tsuchi PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tsuchi
  PUBLIC OpenMP::OpenMP_CXX
  PRIVATE tsuchi_warnings yaml-cpp spdlog::spdlog Eigen3::Eigen ${HDF5_C_LIBRARIES} ${CMAKE_DL_LIBS})
target_include_directories(tsuchi PRIVATE ${HDF5_C_INCLUDE_DIRS})
set_target_properties(tsuchi PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
set_target_properties(tsuchi PROPERTIES EXPORT_NAME core)  # tsuchi::core, as in this tree
install(TARGETS tsuchi EXPORT TsuchiTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/tsuchi DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
