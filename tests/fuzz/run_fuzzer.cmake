# cmake -DFUZZER=... -DSOURCE=... -DWORK=... -DRUNS=... -P run_fuzzer.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/corpus ${WORK}/artifacts)
execute_process(
  COMMAND ${FUZZER} -seed=1 -runs=${RUNS} -max_len=16384 -timeout=20 -rss_limit_mb=2048
          -malloc_limit_mb=2048 -dict=${SOURCE}/tests/fuzz/scenario.dict
          -artifact_prefix=${WORK}/artifacts/ -print_final_stats=1
          ${WORK}/corpus ${SOURCE}/share/scenarios/verification ${SOURCE}/share/scenarios/examples
          ${SOURCE}/share/scenarios/direct_shear ${SOURCE}/tests/bad_input/scenario
  RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "fuzz_scenario found a failure (exit ${result}); the input is in "
                      "${WORK}/artifacts: add it to tests/bad_input with the message it should give")
endif()
