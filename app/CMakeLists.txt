# The broach executable: the command-line front end over the libraries.
file(GLOB BROACH_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(broach ${BROACH_APP_SOURCES})
target_link_libraries(broach PRIVATE broach_gap broach_postproc broach_sweep broach_classify broach_solver CLI11::CLI11)
set_target_properties(broach PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# cmake --install BUILD --prefix PREFIX: PREFIX/bin/broach, and the scripts it runs in
# PREFIX/share/broach/scripts, where it looks for them first (solver/child_process.hpp).
# Debian's libhdf5 lives outside the loader's default folders: keep its RPATH when installed.
set_target_properties(broach PROPERTIES INSTALL_RPATH_USE_LINK_PATH TRUE)
install(TARGETS broach RUNTIME DESTINATION bin)
file(GLOB BROACH_PLOT_SCRIPTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scripts/*.py)
install(FILES ${BROACH_PLOT_SCRIPTS} DESTINATION share/broach/scripts)
