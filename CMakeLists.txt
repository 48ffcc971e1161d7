cmake_minimum_required(VERSION 3.20)
project(linework VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

# Same arithmetic at every optimisation level and with every compiler:
# no fused multiply-add contraction.
add_compile_options(-ffp-contract=off)

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# zlib deflates our PNGs: several times faster than stb_image_write's encoder.
find_package(ZLIB REQUIRED)
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
# The glTF compression extensions: KHR_draco_mesh_compression (libdraco-dev)
# and EXT_meshopt_compression (libmeshoptimizer-dev), both by their CMake
# package files. Draco linked statically (its static target, in the same
# package): its shared library cost every run 1 ms of start-up.
find_package(draco REQUIRED)
find_package(meshoptimizer REQUIRED)
# Cairo writes the PDF sheets (vector lines): Debian's libcairo2-dev, by pkg-config;
# its header only: sheet_pdf.cpp opens libcairo.so.2 when a PDF is made (its
# libraries cost every run 3 ms of loading otherwise).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# --- the library --------------------------------------------------------
file(GLOB LW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rasterizer/*.cpp)
add_library(rasterizer STATIC ${LW_SOURCES})
target_include_directories(rasterizer
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/rasterizer/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/rasterizer ${STB_INCLUDE_DIR} ${CAIRO_INCLUDE_DIRS})
target_link_libraries(rasterizer PUBLIC glm::glm PRIVATE nlohmann_json::nlohmann_json Threads::Threads ZLIB::ZLIB
  draco::draco_static meshoptimizer::meshoptimizer ${CMAKE_DL_LIBS})
target_compile_options(rasterizer PRIVATE -Wall -Wextra)

# --- the command --------------------------------------------------------
file(GLOB LW_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(linework ${LW_CLI_SOURCES})
target_link_libraries(linework PRIVATE rasterizer CLI11::CLI11)
target_include_directories(linework PRIVATE rasterizer)  # explain.hpp, an internal header
target_compile_options(linework PRIVATE -Wall -Wextra)

# --- tests ----------------------------------------------------------------
option(LINEWORK_TESTS "Build the tests" ON)
if(LINEWORK_TESTS)
  enable_testing()
  add_subdirectory(tests)
  # The loader's tests write compressed files with the two encoders.
  target_link_libraries(linework_tests PRIVATE draco::draco_static meshoptimizer::meshoptimizer)
endif()

# --- benchmarks -------------------------------------------------------------
add_subdirectory(bench)

# --- optional parts, one file each ------------------------------------------
include(cmake/install.cmake OPTIONAL)   # cmake --install: library, header, CMake package
include(cmake/fuzz.cmake OPTIONAL)      # libFuzzer targets (clang only)
