# A project of your own that tests its drawings with linework: renders a
# model with the library and compares it with golden files, by geometry and
# by pixels, in an ordinary GoogleTest test run by ctest.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/linework/is/installed
#   cmake --build build && ctest --test-dir build --output-on-failure
cmake_minimum_required(VERSION 3.20)
project(golden_test LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(linework 0.1 REQUIRED)
find_package(GTest REQUIRED)

add_executable(cube_test cube_test.cpp)
target_link_libraries(cube_test PRIVATE linework::rasterizer GTest::gtest_main)
target_compile_definitions(cube_test PRIVATE DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

enable_testing()
include(GoogleTest)
gtest_discover_tests(cube_test)
