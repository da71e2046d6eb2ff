add_library(tsuchi_test_support STATIC support.cpp output_compare.cpp)
target_include_directories(tsuchi_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(tsuchi_test_support PUBLIC tsuchi::core yaml-cpp GTest::gtest
                      PRIVATE tsuchi_warnings ${HDF5_C_LIBRARIES})
target_compile_definitions(tsuchi_test_support PUBLIC
  TSUCHI_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TSUCHI_BINARY_DIR="${PROJECT_BINARY_DIR}")
