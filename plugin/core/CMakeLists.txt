# The standalone core: no Python, no MeshLab.
file(GLOB LASTRESORT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/internal/*.cpp)
file(GLOB LASTRESORT_CORE_HEADERS CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/include/lastresort/*.h)

add_library(lastresort_core ${LASTRESORT_CORE_SOURCES})
add_library(lastresort::core ALIAS lastresort_core)
set_target_properties(lastresort_core PROPERTIES OUTPUT_NAME lastresort EXPORT_NAME core)
target_include_directories(lastresort_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(lastresort_core PUBLIC cxx_std_17)
# Boundary recovery plans the cavities of far-apart faces on several threads.
find_package(Threads REQUIRED)
target_link_libraries(lastresort_core PUBLIC Threads::Threads)
target_compile_options(lastresort_core PRIVATE -Wall -Wextra)
# Exact predicates rely on IEEE rounding of each operation: a fused multiply-add
# would change the rounding and void the filters' error bounds. -ffp-contract=off
# keeps the compiler from contracting a*b+c into an FMA anywhere in the core
# (the predicates are inlined into their callers, so the flag is library-wide).
target_compile_options(lastresort_core PUBLIC
  $<$<OR:$<CXX_COMPILER_ID:GNU>,$<CXX_COMPILER_ID:Clang>>:-ffp-contract=off>)

# The wheel (SKBUILD) carries only the Python module, which links the core statically.
if(SKBUILD)
  return()
endif()
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS lastresort_core EXPORT lastresortTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${LASTRESORT_CORE_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lastresort)
install(EXPORT lastresortTargets NAMESPACE lastresort::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lastresort)
configure_package_config_file(cmake/lastresortConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/lastresortConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lastresort)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/lastresortConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lastresortConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/lastresortConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lastresort)
