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
# The paper-findings check (scripts/paper_findings.py) on synthetic stores whose verdicts
# are known.
add_test(NAME PaperFindings.Script
         COMMAND /usr/bin/python3 -m unittest discover -s ${PROJECT_SOURCE_DIR}/tests/scripts -p paper_findings_test.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(PaperFindings.Script PROPERTIES TIMEOUT 300
  ENVIRONMENT "BROACH_CACHE_DIR=${BROACH_TEST_CACHE_DIR}")
# The mean force of each model along the wave direction (scripts/mean_forces.py) on traces
# whose earth-frame means are known.
add_test(NAME MeanForces.Script
         COMMAND /usr/bin/python3 -m unittest discover -s ${PROJECT_SOURCE_DIR}/tests/scripts -p mean_forces_test.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(MeanForces.Script PROPERTIES TIMEOUT 60)
# The fault suite (tests/faults/fault_suite.py): the bad-input corpus of bad_inputs.json,
# sweeps and classify killed at random moments, and a full disk during the runs and the
# compaction (a real tmpfs where root allows it, skipped otherwise).
foreach(part bad kill disk)
  add_test(NAME FaultSuite.${part}
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/faults/fault_suite.py $<TARGET_FILE:broach> --part ${part}
           WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties(FaultSuite.${part} PROPERTIES TIMEOUT 600
    ENVIRONMENT "BROACH_CACHE_DIR=${BROACH_TEST_CACHE_DIR}")
endforeach()
