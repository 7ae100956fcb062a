find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB LASTRESORT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(lastresort_core_tests ${LASTRESORT_TEST_SOURCES})
target_include_directories(lastresort_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/plugin/core/src)
target_link_libraries(lastresort_core_tests PRIVATE lastresort::core GTest::gtest_main)
# Exact oracles for predicate tests use GMP rationals.
find_library(GMPXX_LIBRARY gmpxx REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
target_link_libraries(lastresort_core_tests PRIVATE ${GMPXX_LIBRARY} ${GMP_LIBRARY})
gtest_discover_tests(lastresort_core_tests DISCOVERY_TIMEOUT 60)
