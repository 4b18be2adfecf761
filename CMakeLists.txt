cmake_minimum_required(VERSION 3.20)
project(Lantern VERSION 1.1.0 LANGUAGES C CXX)

# Lantern: a physically based renderer (Keller & Wald 2000 photon maps) behind a
# stable C API. core/ is the renderer, capi/ the only door into it, tools/ the
# command line host, tests/ and bench/ measure it.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_package(embree 3.13 REQUIRED)
find_package(TBB REQUIRED)
find_package(TinyGLTF REQUIRED)
# Debian's OpenImageIOConfig.cmake names /usr/include/opencv4 even without
# OpenCV installed; pkg-config gives the same library without that path.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(CLI11 REQUIRED)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# Lantern never reads errno: without this GCC guards every sqrtf with a call path.
add_compile_options(-fno-math-errno)

# The fuzz build (tests/fuzz, run by ./test.sh in build-fuzz/): clang's
# libFuzzer coverage plus AddressSanitizer and UBSan on everything we compile.
option(LANTERN_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(LANTERN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LANTERN_FUZZ needs clang (CC=clang-14 CXX=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(core)
add_subdirectory(capi)
add_subdirectory(tools/lantern)
add_subdirectory(blender_addon)

option(LANTERN_BUILD_TESTS "Build the tests" ON)
if(LANTERN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
