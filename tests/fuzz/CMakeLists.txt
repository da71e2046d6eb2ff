# The libFuzzer target (TSUCHI_FUZZ, clang only; docs/user-guide.md, "Fuzzing"). The whole
# tree is compiled with -fsanitize=fuzzer-no-link (coverage) by the top-level option.
add_executable(fuzz_scenario fuzz_scenario.cpp)
target_link_libraries(fuzz_scenario PRIVATE tsuchi::core tsuchi_warnings)
target_link_options(fuzz_scenario PRIVATE -fsanitize=fuzzer)
add_dependencies(fuzz_scenario tsuchi_linear tsuchi_gimp tsuchi_bspline tsuchi_linear_elastic
                 tsuchi_drucker_prager tsuchi_mohr_coulomb tsuchi_umat tsuchi_velocity
                 tsuchi_gravity tsuchi_traction tsuchi_local_damping tsuchi_rigid_wall
                 tsuchi_shear_plane)
# CI's run: deterministic (a fixed seed and number of runs) from the shipped scenarios and the
# bad-input corpus, new inputs into a scratch folder; a crash leaves crash-<hash> there.
set(TSUCHI_FUZZ_RUNS 50000 CACHE STRING "inputs the fuzz_scenario test tries")
add_test(NAME fuzz_scenario_deterministic
  COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=1
          ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:fuzz_scenario>
          -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
          -DRUNS=${TSUCHI_FUZZ_RUNS} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
set_tests_properties(fuzz_scenario_deterministic PROPERTIES LABELS fuzz TIMEOUT 1200)
