add_executable(tsuchi_app tsuchi.cpp bench.cpp reference_kernel.cpp)
set_target_properties(tsuchi_app PROPERTIES OUTPUT_NAME tsuchi
  BUILD_RPATH "$ORIGIN/../lib" INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(tsuchi_app PRIVATE tsuchi::core tsuchi_warnings spdlog::spdlog)
# the plotting scripts the app calls (element-test PNGs)
target_compile_definitions(tsuchi_app PRIVATE TSUCHI_SHARE_DIR="${PROJECT_SOURCE_DIR}/share")
# --version: the project's version and the commit it was configured at ("unknown" outside git)
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} rev-parse --short=12 HEAD
                OUTPUT_VARIABLE TSUCHI_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE commit_found)
if(NOT commit_found EQUAL 0 OR TSUCHI_COMMIT STREQUAL "")
  set(TSUCHI_COMMIT unknown)
endif()
target_compile_definitions(tsuchi_app PRIVATE TSUCHI_VERSION="${PROJECT_VERSION}"
                           TSUCHI_COMMIT="${TSUCHI_COMMIT}")
# CLI11 (Debian libcli11-dev, header-only): subcommands, --help for each, --version
find_package(CLI11 CONFIG REQUIRED)
target_link_libraries(tsuchi_app PRIVATE CLI11::CLI11)
install(TARGETS tsuchi_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
