cmake_minimum_required(VERSION 3.20)
project(hfr VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HFR_WERROR "Treat warnings as errors" OFF)
option(HFR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HFR_FUZZ "Build the libFuzzer harnesses with clang (cmake/Fuzz.cmake, docs/hardening.md)" OFF)

add_compile_options(-Wall -Wextra)
if(HFR_WERROR)
  add_compile_options(-Werror)
endif()
if(HFR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(HFR_FUZZ)
  include(cmake/Fuzz.cmake)
endif()

find_package(PkgConfig REQUIRED)
# OpenImageIO's CMake package on bookworm names a missing /usr/include/opencv4: use pkg-config.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(OPENEXR REQUIRED IMPORTED_TARGET OpenEXR)
pkg_check_modules(CJSON REQUIRED IMPORTED_TARGET libcjson)
# xxHash's XXH64: the derived-map cache's keys and checksums over whole textures.
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
find_package(OpenCL REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS C)
find_library(MATH_LIBRARY m)
# Embree 3 (Debian libembree-dev), optional: the bench's peer for exact (host/bench/bench_embree.c;
# docs/decisions.md). Without it the bench says Embree is not available.
option(HFR_EMBREE "Use Embree 3 as the bench's peer for exact when it is found" ON)
if(HFR_EMBREE)
  find_package(embree 3 CONFIG QUIET)
endif()
if(embree_FOUND)
  message(STATUS "Embree ${EMBREE_VERSION}: the bench traces exact's rays through it too")
else()
  message(STATUS "Embree 3 not found (libembree-dev): the bench runs without its exact peer")
endif()


add_subdirectory(host)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
