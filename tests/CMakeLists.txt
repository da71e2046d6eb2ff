# The ABI-mismatch plugin: built against a wrong ABI version, kept out of the plugin directory.
tsuchi_add_plugin(test_bad_abi SOURCES plugins/bad_abi.cpp NO_INSTALL
                  OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins/bad_abi)
target_compile_definitions(tsuchi_test_bad_abi PRIVATE TSUCHI_PLUGIN_ABI_VERSION=999u)

# A plugin whose constructor writes a file when loaded: `check` must not load it.
tsuchi_add_plugin(test_load_marker SOURCES plugins/load_marker.cpp NO_INSTALL
                  OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins/load_marker)

# The plugin guide's constraint (a Coulomb floor), built as written there.
tsuchi_add_plugin(test_coulomb_floor SOURCES plugins/coulomb_floor.cpp NO_INSTALL
                  OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins/coulomb_floor)

# A law that goes wrong on purpose, for the messages a user sees then (test_law_errors).
tsuchi_add_plugin(test_faulty_law SOURCES plugins/faulty_law.cpp NO_INSTALL
                  OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins/faulty_law)

# A law that sets its state from the start (test_law_errors, "initial state").
tsuchi_add_plugin(test_initial_state_law SOURCES plugins/initial_state_law.cpp NO_INSTALL
                  OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins/initial_state_law)

# A probe comparing the bodies' layout conditions validate against with the particles made.
tsuchi_add_plugin(test_layout_probe SOURCES plugins/layout_probe.cpp NO_INSTALL
                  OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins/layout_probe)

set(TSUCHI_TESTS
  test_schema
  test_time_function
  test_scenario
  test_graded_grid
  test_plugin_loading
  test_vibrating_bar
  test_elastic_column
  test_colliding_disks
  test_threads
  test_three_dimensional
  test_kinematics
  test_output
  test_element_test
  test_law_errors
  test_law_kit
  test_soil_scenarios
  test_conditions
  test_constraints
  test_phases
  test_footing
  test_bad_input
  test_memory
  test_contact
  test_contact_slow
  test_restart
  test_restart_slow
  test_direct_shear
  test_velocity_transfer
  test_separation
  test_energy_ledger
  test_symmetry_face)
# Labels (ctest -L fast / -L slow): the suites whose cases take seconds to minutes are slow
# (the direct shear models, the thread-count runs, the footing, the collapses of the symmetry
# face); every other case is fast.
set(TSUCHI_SLOW_TESTS test_direct_shear test_threads test_footing test_contact_slow
                      test_restart_slow test_symmetry_face)
foreach(t ${TSUCHI_TESTS})
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE tsuchi::core tsuchi_test_support tsuchi_warnings
                        GTest::gtest_main)
  add_dependencies(${t} tsuchi_app tsuchi_linear tsuchi_linear_elastic tsuchi_velocity
                   tsuchi_gravity tsuchi_drucker_prager tsuchi_mohr_coulomb tsuchi_modified_cam_clay tsuchi_gimp tsuchi_bspline tsuchi_local_damping tsuchi_traction tsuchi_rigid_wall tsuchi_shear_plane tsuchi_test_bad_abi
                   tsuchi_test_load_marker)
  # one OpenMP thread per test process: ctest runs two processes on the two cores (the
  # thread-count test asks for its two threads itself)
  if(t IN_LIST TSUCHI_SLOW_TESTS)
    set(label slow)
  else()
    set(label fast)
  endif()
  gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1"
                       LABELS ${label})
endforeach()
add_executable(compare_outputs compare_outputs.cpp)
target_link_libraries(compare_outputs PRIVATE tsuchi_test_support tsuchi_warnings)
add_dependencies(test_restart compare_outputs tsuchi_test_layout_probe)
foreach(t test_output test_restart test_restart_slow)
  target_include_directories(${t} PRIVATE ${HDF5_C_INCLUDE_DIRS})
  target_link_libraries(${t} PRIVATE ${HDF5_C_LIBRARIES})
endforeach()

# Fortran UMATs for the umat adapter's test (plugins/laws/umat/test_umat.cpp).
add_subdirectory(umat)

# A plugin built in the other build mode (debug in a release build and vice versa).
tsuchi_add_plugin(test_other_mode SOURCES plugins/other_mode.cpp NO_INSTALL
                  OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins/other_mode)
target_compile_options(tsuchi_test_other_mode PRIVATE $<IF:$<CONFIG:Debug>,-DNDEBUG,-UNDEBUG>)
add_dependencies(test_plugin_loading tsuchi_test_other_mode)
add_dependencies(test_constraints tsuchi_test_coulomb_floor)
add_dependencies(test_scenario tsuchi_test_layout_probe)
add_dependencies(test_law_errors tsuchi_test_faulty_law tsuchi_test_initial_state_law)
add_dependencies(test_law_kit tsuchi_test_faulty_law)
target_compile_definitions(test_law_kit PRIVATE
  TSUCHI_TEST_FAULTY_LAW_DIR="${CMAKE_CURRENT_BINARY_DIR}/plugins/faulty_law")
target_compile_definitions(test_law_errors PRIVATE
  TSUCHI_TEST_FAULTY_LAW_DIR="${CMAKE_CURRENT_BINARY_DIR}/plugins/faulty_law"
  TSUCHI_TEST_INITIAL_STATE_LAW_DIR="${CMAKE_CURRENT_BINARY_DIR}/plugins/initial_state_law")

# Out-of-tree plugins: install into a temporary prefix, build share/examples/undrained_clay
# against it with find_package(Tsuchi), run its scenario (needs the whole build first).
add_test(NAME OutOfTree.ExampleLawBuildsAgainstTheInstalledTsuchi
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_out_of_tree.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/out_of_tree)

# docs/plugin-guide.md "Using a UMAT", command by command (gfortran, element tests, a run).
# seeded SIGKILLs (the seed printed: the time), SIGTERM and a kill inside a checkpoint's write
add_test(NAME Restart.KilledRunsEndAsTheyWouldHave
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_restart_kill.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/restart_kill)

add_test(NAME UmatGuide.CommandsRunAsWritten
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_umat_guide.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/umat_guide)

# Regression guard for the benchmark (issue 8): the smallest case runs once in every CI build
# and prints its figures; no timing is asserted. It fails if the reference kernel's result
# depends on the thread count.
# meshio and ParaView's own XDMF reader on the output (paraview, python3-meshio, xvfb)
add_test(NAME Readers.MeshioAndParaViewOpenTheFields
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_readers.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/readers)

# The Python package share/python/tsuchi on 2-D and 3-D runs and on element tests, against the
# files it reads (csv, h5py): values, units, genfromtxt names, errors, `cmake --install`.
add_test(NAME Python.ResultsPackageReadsEveryOutput
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/check_results.py
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/python_results)
set_tests_properties(Python.ResultsPackageReadsEveryOutput PROPERTIES LABELS fast)

# `tsuchi schema --json-schema` (python3-jsonschema): a draft-07 schema that accepts every
# scenario shipped and rejects misspelt keys, unknown parameters, two regions, dt with courant.
add_test(NAME Schema.JsonSchemaAcceptsTheShippedScenarios
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/schema/check_json_schema.py
                 $<TARGET_FILE:tsuchi_app> ${PROJECT_SOURCE_DIR})
set_tests_properties(Schema.JsonSchemaAcceptsTheShippedScenarios PROPERTIES LABELS fast)

add_test(NAME Bench.SmallestCaseRuns
         COMMAND $<TARGET_FILE:tsuchi_app> bench --particles 20000 --steps 5 --repeat 2 --threads 1,2)
set_tests_properties(Bench.SmallestCaseRuns PROPERTIES PASS_REGULAR_EXPRESSION "M particle-steps/s"
                     FAIL_REGULAR_EXPRESSION "RESULT DIFFERS")
set_tests_properties(OutOfTree.ExampleLawBuildsAgainstTheInstalledTsuchi
                     UmatGuide.CommandsRunAsWritten Bench.SmallestCaseRuns
                     Restart.KilledRunsEndAsTheyWouldHave Readers.MeshioAndParaViewOpenTheFields
                     PROPERTIES LABELS slow)
