# A program outside the project that links the installed core: proves it stands alone.
cmake_minimum_required(VERSION 3.20)
project(lastresort_find_package_example LANGUAGES CXX)
find_package(lastresort 0.1 REQUIRED)
add_executable(tetrahedralize_cube main.cpp)
target_link_libraries(tetrahedralize_cube PRIVATE lastresort::core)
