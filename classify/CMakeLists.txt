# broach_classify knows nothing of the solver: trace in, outcome out (broach_core for its
# error type and text routines).
broach_module(broach_classify ${CMAKE_CURRENT_SOURCE_DIR} broach_core)
