cmake_minimum_required(VERSION 3.20)
project(playful VERSION 0.1.0 DESCRIPTION "Self-organising robots: homeokinesis on ODE bodies"
        LANGUAGES C CXX)

# options
option(PLAYFUL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PLAYFUL_WITH_EGL "Build the EGL surfaceless render backend (needs libegl-dev)" ON)
option(PLAYFUL_BUILD_TESTS "Build the tests (top-level builds only)" ${PROJECT_IS_TOP_LEVEL})
option(PLAYFUL_BUILD_BENCHMARKS "Build the benchmarks (top-level builds only)" ${PROJECT_IS_TOP_LEVEL})
option(PLAYFUL_BUILD_SIMULATIONS "Build the experiment programs" ${PROJECT_IS_TOP_LEVEL})
option(PLAYFUL_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; see scripts/fuzz.sh)" OFF)
set(PLAYFUL_PYTHON AUTO CACHE STRING
    "Build the Python module in python/: AUTO (when pybind11, Python 3 and numpy are found), ON, OFF")
set_property(CACHE PLAYFUL_PYTHON PROPERTY STRINGS AUTO ON OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)

include(GNUInstallDirs)
include(PlayfulWarnings)
include(PlayfulDependencies)

if(PLAYFUL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# fuzzing: the whole library with coverage for libFuzzer and the sanitizers
if(PLAYFUL_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(src)

if(PLAYFUL_FUZZ)
  add_subdirectory(fuzz)
endif()

if(PLAYFUL_BUILD_SIMULATIONS)
  add_subdirectory(simulations)
  add_subdirectory(tools)
endif()

if(PLAYFUL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# the Python bindings (docs/python.md). Not in a sanitizer build: a Python extension under ASan
# needs libasan preloaded into the interpreter, so there its tests are reported as skipped
if(PLAYFUL_SANITIZE OR PLAYFUL_FUZZ)
  if(PLAYFUL_BUILD_TESTS)
    find_program(BASH bash REQUIRED)
    add_test(NAME python.sanitizer_build
             COMMAND ${BASH} -c "echo 'SKIP: the Python module is not built with the sanitizers'; exit 77")
    set_tests_properties(python.sanitizer_build PROPERTIES SKIP_RETURN_CODE 77)
  endif()
else()
  include(PlayfulPython)
  if(PLAYFUL_PYTHON_ENABLED)
    add_subdirectory(python)
  endif()
endif()

if(PLAYFUL_BUILD_BENCHMARKS)
  find_package(benchmark CONFIG)
  if(benchmark_FOUND)
    add_subdirectory(benchmarks)
  else()
    message(STATUS "playful: Google Benchmark not found, benchmarks not built")
  endif()
endif()

include(PlayfulInstall)
