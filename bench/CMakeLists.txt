# Speed is measured here, never by timed assertions in tests.
file(GLOB BROACH_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${BROACH_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE broach_sweep broach_solver benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE BROACH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
# Each program starts and registers its benchmarks (some build the KNRM craft while they
# register): a test that it does, with nothing timed.
if(BROACH_BUILD_TESTS)
  foreach(src ${BROACH_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_test(NAME Bench.${name}.Registers COMMAND ${name} --benchmark_list_tests=true)
    set_tests_properties(Bench.${name}.Registers PROPERTIES TIMEOUT 300
      ENVIRONMENT "BROACH_CACHE_DIR=${PROJECT_BINARY_DIR}/test-cache")
  endforeach()
endif()
