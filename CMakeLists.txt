cmake_minimum_required(VERSION 3.25)
project(broach VERSION 0.1.0 LANGUAGES C CXX)

# broach: surf-riding and broaching maps for fast craft in following seas.
# Every dependency is a Debian 12 package (scripts/setup installs them).

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BROACH_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(BROACH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(BROACH_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(BROACH_FUZZ "Link the fuzz targets with libFuzzer (clang only; scripts/fuzz)" OFF)
option(BROACH_WERROR "Treat compiler warnings as errors (scripts/build sets it under CI)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(HDF5 REQUIRED COMPONENTS C)
add_library(hdf5_c INTERFACE)
target_include_directories(hdf5_c INTERFACE ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(hdf5_c INTERFACE ${HDF5_C_LIBRARIES})
target_compile_definitions(hdf5_c INTERFACE ${HDF5_C_DEFINITIONS})
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Common settings shared by every broach target (no global flag overwrites).
add_library(broach_options INTERFACE)
target_compile_features(broach_options INTERFACE cxx_std_20)
target_compile_options(broach_options INTERFACE -Wall -Wextra -Wpedantic)
if(BROACH_WERROR)
  # GCC 12's -Wmaybe-uninitialized reports false positives in inlined std::string code at
  # -O3 (a value-initialised aggregate holding strings): shown, but not fatal.
  target_compile_options(broach_options INTERFACE -Werror -Wno-error=maybe-uninitialized)
endif()
# Determinism: no fused multiply-add contraction differences between code paths.
target_compile_options(broach_options INTERFACE -ffp-contract=off)
target_include_directories(broach_options INTERFACE ${PROJECT_SOURCE_DIR})
if(BROACH_SANITIZE)
  target_compile_options(broach_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(broach_options INTERFACE -fsanitize=address,undefined)
endif()
if(BROACH_FUZZ)
  target_compile_options(broach_options INTERFACE -fsanitize=fuzzer-no-link)
endif()

# One library per top-level module, from every .cpp under its folder (new files need no
# CMake edit), but for solver/core/, which is broach_core. A module with no sources yet is
# an interface library.
function(broach_module name dir)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
  list(FILTER srcs EXCLUDE REGEX "^${PROJECT_SOURCE_DIR}/solver/core/")
  if(srcs)
    add_library(${name} STATIC ${srcs})
    target_link_libraries(${name} PUBLIC ${ARGN})
  else()
    add_library(${name} INTERFACE)
    target_link_libraries(${name} INTERFACE ${ARGN})
  endif()
endfunction()

# The version that enters every job id: a changed solver never reuses stale results.
set(BROACH_SOLVER_VERSION "${PROJECT_VERSION}")

add_subdirectory(solver)
add_subdirectory(classify)
add_subdirectory(sweep)
add_subdirectory(postproc)
add_subdirectory(gap)
add_subdirectory(app)

if(BROACH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(BROACH_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
