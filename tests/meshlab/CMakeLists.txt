# The core's own answers for tests/meshlab, to compare the plugin's output with.
add_executable(lastresort_meshlab_test_tool meshlab_test_tool.cpp)
target_link_libraries(lastresort_meshlab_test_tool PRIVATE lastresort::core)

# The plugin's MeshLab-free part, tested without MeshLab (GoogleTest, run by ctest).
if(LASTRESORT_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
  add_executable(lastresort_meshlab_glue_tests meshlab_glue_test.cpp)
  target_link_libraries(lastresort_meshlab_glue_tests PRIVATE lastresort_meshlab_glue GTest::gtest_main)
  gtest_discover_tests(lastresort_meshlab_glue_tests DISCOVERY_TIMEOUT 60)
endif()
