# The core's own answers for tests/meshlab, to compare the plugin's output with.
add_executable(lastresort_meshlab_test_tool meshlab_test_tool.cpp)
target_link_libraries(lastresort_meshlab_test_tool PRIVATE lastresort::core)
target_compile_definitions(lastresort_meshlab_test_tool PRIVATE
  LASTRESORT_HAS_BOUNDARY_RECOVERY=$<BOOL:${LASTRESORT_HAS_BOUNDARY_RECOVERY}>)
