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
# The bundled samples travel with the package, so `lastresort demo` works from a wheel.
install(FILES ${PROJECT_SOURCE_DIR}/sample_meshes/folded_sphere.ply
              ${PROJECT_SOURCE_DIR}/sample_meshes/folded_sphere_small.ply
              ${PROJECT_SOURCE_DIR}/sample_meshes/nested_shells.ply
              ${PROJECT_SOURCE_DIR}/sample_meshes/twin_boxes.ply
              ${PROJECT_SOURCE_DIR}/sample_meshes/schonhardt.ply
        DESTINATION lastresort/samples)
# Type stubs generated from the built module, so they never drift from the bindings.
nanobind_add_stub(_core_stub MODULE _core OUTPUT _core.pyi
                  PYTHON_PATH $<TARGET_FILE_DIR:_core> DEPENDS _core)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/_core.pyi DESTINATION lastresort)
