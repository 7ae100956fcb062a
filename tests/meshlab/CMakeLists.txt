# The core's own answers for tests/meshlab, to compare the plugin's output with.
add_executable(lastresort_meshlab_test_tool meshlab_test_tool.cpp)
target_link_libraries(lastresort_meshlab_test_tool PRIVATE lastresort::core)
# Parts of the core that land during development (see plugin/meshlab/CMakeLists.txt).
foreach(part DELAUNAY BOUNDARY_RECOVERY IMPROVE)
  target_compile_definitions(lastresort_meshlab_test_tool PRIVATE
    LASTRESORT_HAS_${part}=$<BOOL:${LASTRESORT_HAS_${part}}>)
endforeach()
