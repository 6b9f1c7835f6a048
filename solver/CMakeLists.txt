# broach_core (solver/core/): what every module shares and nothing else — the input error
# with its paths, the JSON reader, numbers and CSV fields as text. classify links only this.
add_library(broach_core STATIC ${CMAKE_CURRENT_SOURCE_DIR}/core/input_error.cpp ${CMAKE_CURRENT_SOURCE_DIR}/core/json_reader.cpp)
target_link_libraries(broach_core PUBLIC broach_options nlohmann_json::nlohmann_json)
# broach_solver: geometry, hydrostatics, force models, equations of motion, runs.
broach_module(broach_solver ${CMAKE_CURRENT_SOURCE_DIR} broach_core Eigen3::Eigen)
target_compile_definitions(broach_solver PUBLIC BROACH_SOLVER_VERSION="${BROACH_SOLVER_VERSION}")
# child_process.cpp falls back to the source tree's scripts/ (see find_script).
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/child_process.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  BROACH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
