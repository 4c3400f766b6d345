cmake_minimum_required(VERSION 3.20)
project(hisnet VERSION 0.1.0 LANGUAGES CXX)

# Pipeline, one library per stage:
#   network/ (value types, parsers) -> enumeration/ -> symbolic/ (GiNaC) -> codegen/ (GiNaC)
#   -> generated/ (checked-in evaluators) -> runtime/ (numerics, vehicle, load cases, models,
#   optimiser; no GiNaC) -> physical/ (nonlinear evaluator) -> study/ (design studies) -> cli/
# OFF: no GiNaC at all (not even looked for): the GiNaC-free layers, their tests, and a hisnet
# program with the built-in models only (docs/DESIGN.md, Models).
option(HISNET_BUILD_SYMBOLIC "Build symbolic/ and codegen/ (needs GiNaC)" ON)
option(HISNET_BUILD_TESTS "Build the test suite" ON)
option(HISNET_BUILD_EXAMPLES "Build examples/" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(HisnetWarnings)
include(HisnetDeps)
# Sanitizer and fuzzing builds (docs/TESTING.md): make sanitize, make fuzz.
include(HisnetFuzz)
include(HisnetSanitize)

if(HISNET_BUILD_TESTS)
  enable_testing()
endif()

# Each layer adds itself only when present, so a partial checkout still configures.
# HISNET_SKIP_LAYERS (a list, e.g. "runtime;physical") leaves layers out while they are reworked.
set(HISNET_SKIP_LAYERS "" CACHE STRING "layers to leave out of the build (development aid)")
foreach(layer support network enumeration symbolic codegen codegen/models generated runtime runtime/models runtime/optimization physical study cli python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt AND NOT layer IN_LIST HISNET_SKIP_LAYERS)
    add_subdirectory(${layer})
  endif()
endforeach()
if(HISNET_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(HISNET_BUILD_EXAMPLES AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/examples/CMakeLists.txt)
  add_subdirectory(examples)
endif()

if(TARGET hisnet_models_runtime AND TARGET hisnet_jit AND TARGET hisnet)
  include(HisnetInstall)
endif()
