# libFuzzer targets over the core, built by .ci/fuzz.sh only (not part of the
# normal build): clang, -fsanitize=fuzzer,address,undefined.
cmake_minimum_required(VERSION 3.20)
project(lastresort_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang (CMAKE_CXX_COMPILER=clang++)")
endif()

# The core to fuzz; another checkout's core can be given to fuzz work in progress.
set(LASTRESORT_CORE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../../plugin/core CACHE PATH "plugin/core to fuzz")
set(CORE ${LASTRESORT_CORE_DIR})
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${CORE}/src/*.cpp ${CORE}/src/internal/*.cpp)
set(SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

# The core with coverage instrumentation for libFuzzer, but no fuzzer main.
add_library(core_fuzz STATIC ${CORE_SOURCES})
target_include_directories(core_fuzz PUBLIC ${CORE}/include PRIVATE ${CORE}/src)
target_compile_options(core_fuzz PUBLIC -ffp-contract=off -g ${SANITIZERS} -fsanitize=fuzzer-no-link)

find_library(GMPXX_LIBRARY gmpxx REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)

function(fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE core_fuzz ${GMPXX_LIBRARY} ${GMP_LIBRARY})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${SANITIZERS})
endfunction()

fuzz_target(fuzz_medit_io)
fuzz_target(fuzz_delaunay)
# Targets over parts of the core that other work lands later: built once their
# sources exist.
if(EXISTS ${CORE}/src/cavity_search.cpp)
  fuzz_target(fuzz_cavity)
endif()
if(EXISTS ${CORE}/src/boundary_recovery.cpp)
  fuzz_target(fuzz_recovery)
endif()
