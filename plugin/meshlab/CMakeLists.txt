# filter_lastresort: the MeshLab 2020.09 filter plugin (MeshFilterInterface).
#
# MeshLab has no development package: MESHLAB_SDK_DIR is the unpacked Debian
# source package of the installed meshlab (src/common headers, bundled vcglib),
# as .ci/meshlab_sdk.sh prepares it; the plugin links the installed
# libmeshlab-common.so, so it must match the installed meshlab's version.
set(MESHLAB_SDK_DIR "" CACHE PATH
    "MeshLab 2020.09 source folder (with src/common/interfaces.h and vcglib/), see .ci/meshlab_sdk.sh")
if(NOT EXISTS "${MESHLAB_SDK_DIR}/src/common/interfaces.h")
  message(FATAL_ERROR "MESHLAB_SDK_DIR='${MESHLAB_SDK_DIR}' has no src/common/interfaces.h: "
                      "run  MESHLAB_SDK_DIR=$(bash .ci/meshlab_sdk.sh | tail -n1)  and pass "
                      "-DMESHLAB_SDK_DIR=$MESHLAB_SDK_DIR")
endif()
find_library(MESHLAB_COMMON_LIBRARY NAMES meshlab-common
             PATHS /usr/lib/x86_64-linux-gnu/meshlab /usr/lib/meshlab /usr/lib64/meshlab
             DOC "the installed MeshLab's libmeshlab-common.so")
if(NOT MESHLAB_COMMON_LIBRARY)
  message(FATAL_ERROR "libmeshlab-common.so not found: install meshlab (apt-get install meshlab) "
                      "or set MESHLAB_COMMON_LIBRARY")
endif()
get_filename_component(MESHLAB_LIBRARY_DIR "${MESHLAB_COMMON_LIBRARY}" DIRECTORY)
set(MESHLAB_PLUGIN_INSTALL_DIR "${MESHLAB_LIBRARY_DIR}/plugins" CACHE PATH
    "where the installed MeshLab looks for plugins")

find_package(Qt5 REQUIRED COMPONENTS Core Gui Widgets OpenGL Xml)
find_package(OpenGL REQUIRED)
find_package(GLEW REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

# The MeshLab-independent part: surface/tet file/core glue, testable without MeshLab.
add_library(lastresort_meshlab_glue STATIC lastresort_filters.cpp point_matching.cpp)
target_include_directories(lastresort_meshlab_glue PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lastresort_meshlab_glue PUBLIC lastresort::core)
target_compile_options(lastresort_meshlab_glue PRIVATE -Wall -Wextra)

# The adapter: every MeshLab API call lives in filter_lastresort.cpp.
add_library(filter_lastresort MODULE filter_lastresort.cpp filter_lastresort.h)
set_target_properties(filter_lastresort PROPERTIES AUTOMOC ON PREFIX "lib")
target_compile_definitions(filter_lastresort PRIVATE MESHLAB_SCALAR=float)
target_include_directories(filter_lastresort SYSTEM PRIVATE
  ${MESHLAB_SDK_DIR}/src ${MESHLAB_SDK_DIR}/vcglib)
target_link_libraries(filter_lastresort PRIVATE lastresort_meshlab_glue ${MESHLAB_COMMON_LIBRARY}
  Qt5::Core Qt5::Gui Qt5::Widgets Qt5::OpenGL Qt5::Xml OpenGL::GL GLEW::GLEW Eigen3::Eigen)
target_link_options(filter_lastresort PRIVATE -Wl,--no-undefined)
# Into the system MeshLab's folder, so only on request (cmake --install BUILD --component meshlab),
# never as part of installing the core under a prefix.
install(TARGETS filter_lastresort LIBRARY DESTINATION ${MESHLAB_PLUGIN_INSTALL_DIR}
        COMPONENT meshlab EXCLUDE_FROM_ALL)

# The test helper and the glue's GoogleTest suite in tests/meshlab (testing is
# enabled here too: the top level enables it only after this directory).
if(LASTRESORT_BUILD_TESTS)
  enable_testing()
endif()
add_subdirectory(${PROJECT_SOURCE_DIR}/tests/meshlab ${PROJECT_BINARY_DIR}/tests/meshlab)
