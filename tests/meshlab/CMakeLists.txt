# The core's own answers for tests/meshlab, to compare the plugin's output with.
add_executable(lastresort_meshlab_test_tool meshlab_test_tool.cpp)
target_link_libraries(lastresort_meshlab_test_tool PRIVATE lastresort::core)
# Parts of the core that land during development (see plugin/meshlab/CMakeLists.txt).
foreach(part DELAUNAY BOUNDARY_RECOVERY IMPROVE)
  target_compile_definitions(lastresort_meshlab_test_tool PRIVATE
    LASTRESORT_HAS_${part}=$<BOOL:${LASTRESORT_HAS_${part}}>)
endforeach()

# The plugin's MeshLab-free part, tested without MeshLab (GoogleTest, run by ctest).
if(LASTRESORT_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
  add_executable(lastresort_meshlab_glue_tests meshlab_glue_test.cpp)
  target_link_libraries(lastresort_meshlab_glue_tests PRIVATE lastresort_meshlab_glue GTest::gtest_main)
  target_compile_definitions(lastresort_meshlab_glue_tests PRIVATE
    LASTRESORT_HAS_DELAUNAY=$<BOOL:${LASTRESORT_HAS_DELAUNAY}>)
  gtest_discover_tests(lastresort_meshlab_glue_tests DISCOVERY_TIMEOUT 60)
endif()
