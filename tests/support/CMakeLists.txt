add_library(tsuchi_test_support STATIC support.cpp)
target_include_directories(tsuchi_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tsuchi_test_support PUBLIC tsuchi::core yaml-cpp GTest::gtest
                      PRIVATE tsuchi_warnings)
target_compile_definitions(tsuchi_test_support PUBLIC
  TSUCHI_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TSUCHI_BINARY_DIR="${PROJECT_BINARY_DIR}")
