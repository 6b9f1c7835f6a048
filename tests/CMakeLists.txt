include(GoogleTest)
set(BROACH_TEST_CACHE_DIR ${PROJECT_BINARY_DIR}/test-cache)
# One test executable per module, each TEST its own CTest entry, so a failure names itself.
function(broach_module_tests module)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(${module}_tests ${srcs})
  target_link_libraries(${module}_tests PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${module}_tests PRIVATE
    BROACH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BROACH_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # One panel-method cache for the whole test session (docs/bem.md): each hydrodynamic
  # database is computed once, by the first test that needs it, while the others wait.
  gtest_discover_tests(${module}_tests WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
    DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600
    ENVIRONMENT "BROACH_CACHE_DIR=${BROACH_TEST_CACHE_DIR}")
endfunction()
broach_module_tests(solver broach_solver broach_sweep)
broach_module_tests(classify broach_classify)
broach_module_tests(sweep broach_sweep)
broach_module_tests(postproc broach_postproc)
broach_module_tests(gap broach_gap broach_sweep)
# End-to-end tests of the broach executable (exit codes, messages, outputs).
broach_module_tests(app broach_solver broach_sweep)
if(TARGET app_tests)
  add_dependencies(app_tests broach)
endif()
# Labels for the discovered tests (ctest -L slow / -LE slow), after their include files;
# the names are checked against the sources here.
set(BROACH_CHECK_TEST_NAMES ON)
include(${CMAKE_CURRENT_SOURCE_DIR}/labels.cmake)
unset(BROACH_CHECK_TEST_NAMES)
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/labels.cmake)
# The paper-findings check (scripts/paper_findings.py) on synthetic stores whose verdicts
# are known.
add_test(NAME PaperFindings.Script
         COMMAND /usr/bin/python3 -m unittest discover -s ${PROJECT_SOURCE_DIR}/tests/scripts -p paper_findings_test.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(PaperFindings.Script PROPERTIES TIMEOUT 300 LABELS slow
  ENVIRONMENT "BROACH_CACHE_DIR=${BROACH_TEST_CACHE_DIR}")
# The mean force of each model along the wave direction (scripts/mean_forces.py) on traces
# whose earth-frame means are known.
add_test(NAME MeanForces.Script
         COMMAND /usr/bin/python3 -m unittest discover -s ${PROJECT_SOURCE_DIR}/tests/scripts -p mean_forces_test.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(MeanForces.Script PROPERTIES TIMEOUT 60)
# cmake --install into a scratch prefix; the installed broach runs a sweep and draws its maps.
add_test(NAME Install.BroachRunsFromThePrefixAndFindsItsScripts
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DPREFIX=${PROJECT_BINARY_DIR}/test-scratch/install
                 -DCASE=${PROJECT_SOURCE_DIR}/cases/knrm-concept2/case.json -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.cmake)
set_tests_properties(Install.BroachRunsFromThePrefixAndFindsItsScripts PROPERTIES TIMEOUT 300
  ENVIRONMENT "BROACH_CACHE_DIR=${BROACH_TEST_CACHE_DIR}")
# scripts/same_runs.py, which tells whether two stores hold the same runs bit for bit.
add_test(NAME SameRuns.Script
         COMMAND /usr/bin/python3 -m unittest discover -s ${PROJECT_SOURCE_DIR}/tests/scripts -p same_runs_test.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(SameRuns.Script PROPERTIES TIMEOUT 60)
# The threshold figures of scripts/plot_quasi_steady.py: one per plane of the data.
add_test(NAME PlotQuasiSteady.Script
         COMMAND /usr/bin/python3 -m unittest discover -s ${PROJECT_SOURCE_DIR}/tests/scripts -p plot_quasi_steady_test.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(PlotQuasiSteady.Script PROPERTIES TIMEOUT 120)
# The fault suite (tests/faults/fault_suite.py): the bad-input corpus of bad_inputs.json,
# sweeps and classify killed at random moments, and a full disk during the runs and the
# compaction (a real tmpfs where root allows it, skipped otherwise).
foreach(part bad kill disk)
  add_test(NAME FaultSuite.${part}
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/faults/fault_suite.py $<TARGET_FILE:broach> --part ${part}
           WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  # Under the sanitizers every sweep of the kill part runs about five times slower.
  if(BROACH_SANITIZE)
    set(fault_timeout 2400)
  else()
    set(fault_timeout 600)
  endif()
  set_tests_properties(FaultSuite.${part} PROPERTIES TIMEOUT ${fault_timeout} LABELS "slow;faults"
    ENVIRONMENT "BROACH_CACHE_DIR=${BROACH_TEST_CACHE_DIR}")
endforeach()
# Fuzz targets (tests/fuzz): each parser fed arbitrary bytes. Every build runs each on its
# seeds and a fixed number of seeded mutations (standalone_driver.cpp); scripts/fuzz runs
# them under libFuzzer (clang, BROACH_FUZZ).
set(fuzz_targets
  "case_json|broach_solver|${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds/case_json,${PROJECT_SOURCE_DIR}/cases/knrm-concept2/case.json"
  "sweep_spec|broach_sweep|${PROJECT_SOURCE_DIR}/cases/sweeps"
  "stl|broach_solver|${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds/stl"
  "gdf|broach_solver|${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds/gdf"
  "nemoh|broach_solver|${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds/nemoh"
  "csv_trace|broach_classify|${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds/csv_trace"
  "measured_data|broach_gap|${PROJECT_SOURCE_DIR}/docs/model-gap/measured")
foreach(entry ${fuzz_targets})
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 lib)
  list(GET parts 2 seeds)
  string(REPLACE "," ";" seeds "${seeds}")
  if(BROACH_FUZZ)
    add_executable(${name}_fuzz fuzz/${name}_fuzz.cpp)
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${name}_fuzz fuzz/${name}_fuzz.cpp fuzz/standalone_driver.cpp)
    add_test(NAME Fuzz.${name} COMMAND ${name}_fuzz --iterations 3000 ${seeds})
    set_tests_properties(Fuzz.${name} PROPERTIES TIMEOUT 600)
  endif()
  target_link_libraries(${name}_fuzz PRIVATE ${lib})
  target_compile_definitions(${name}_fuzz PRIVATE BROACH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
