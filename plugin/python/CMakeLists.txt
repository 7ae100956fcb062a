# nanobind module lastresort._core: arrays in, arrays out, core errors mapped to
# the exception classes of lastresort.errors.
find_package(Python 3.9 COMPONENTS Interpreter Development.Module REQUIRED)
execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_ROOT)
find_package(nanobind CONFIG REQUIRED)
file(GLOB LASTRESORT_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
nanobind_add_module(_core NB_STATIC ${LASTRESORT_BINDING_SOURCES})
target_link_libraries(_core PRIVATE lastresort::core)
install(TARGETS _core LIBRARY DESTINATION lastresort)
