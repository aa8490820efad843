# SceneSeer-style text-to-scene system: the root holds the options, the shared warning target
# and the sub-projects. Each folder defines its own library target and thin tool.
cmake_minimum_required(VERSION 3.25)
project(sceneseer VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(SCENESEER_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SCENESEER_BUILD_BENCH "Build the benchmarks" ON)
option(SCENESEER_BUILD_FUZZER "Build the libFuzzer targets of the parser and the readers (clang only; scripts/fuzz.sh)" OFF)

# Where the tools of the build tree look for the KB when neither --kb nor SCENESEER_KB is
# given, and for the curated data; installed tools use their prefix instead (kb/default_paths.h).
set(SCENESEER_DEFAULT_KB "${CMAKE_BINARY_DIR}/kb/default.kb" CACHE FILEPATH "Default KB path")
set(SCENESEER_DATA_DIR "${CMAKE_SOURCE_DIR}/data" CACHE PATH "Curated lexicon and taxonomy")
set(SCENESEER_SCHEMA_DIR "${CMAKE_SOURCE_DIR}/schema" CACHE PATH "KB schema")

add_library(sceneseer_warnings INTERFACE)
target_compile_options(sceneseer_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)

find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(kb)
add_subdirectory(kbuild)
add_subdirectory(generate)
add_subdirectory(tools)

# install() rules, the exported SceneSeer package and sceneseer-kb.pc (cmake/install.cmake).
include(cmake/install.cmake)

if(SCENESEER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SCENESEER_BUILD_BENCH)
  add_subdirectory(bench)
endif()
