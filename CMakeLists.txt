cmake_minimum_required(VERSION 3.25)
project(yuz VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(YUZ_BUILD_TESTS "Build the test suite" ON)
option(YUZ_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)

# Debian 12 installs OpenColorIO's config file directly in /usr/share/cmake.
if(NOT OpenColorIO_DIR AND EXISTS /usr/share/cmake/OpenColorIOConfig.cmake)
  set(OpenColorIO_DIR /usr/share/cmake)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(YuzDependencies)
include(YuzWarnings)

# Where the executable finds data/ when run from the build tree.
set(YUZ_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

# Fuzz builds (clang): coverage and sanitizers for every library the fuzzers link.
if(YUZ_BUILD_FUZZERS)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Modules, in dependency order: each may use only those above it.
set(YUZ_MODULES core state script database speech timeline scene face accel render image schedule app)
foreach(module IN LISTS YUZ_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/CMakeLists.txt)
    add_subdirectory(src/${module})
  endif()
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()

if(YUZ_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(YUZ_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
