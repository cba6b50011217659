# one test program per file tests/<layer>/test_*.cpp, linked to its layer; ctest runs each.
find_package(GTest REQUIRED)
include(GoogleTest)

# base, control and render tests link their layer alone, which shows it needs nothing above it;
# physics, core and analysis tests add the bodies (robots/) they build; the tests of output, app
# and the robots, which build the bundled programs, link the whole library
set(PLAYFUL_TEST_LAYERS base control physics render core analysis output app robots)

# GoogleTest's and Eigen's headers, parsed once for the tests that have Eigen: a precompiled
# header made by an executable of the tests' own flags, reused by each of them
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp "int main() { return 0; }\n")
add_executable(playful_test_pch ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp)
target_link_libraries(playful_test_pch PRIVATE playful::control GTest::gtest)
target_compile_definitions(playful_test_pch PRIVATE
  PLAYFUL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PLAYFUL_BINARY_DIR="${PROJECT_BINARY_DIR}")
playful_warnings(playful_test_pch)
target_precompile_headers(playful_test_pch PRIVATE <gtest/gtest.h> <Eigen/Core> <Eigen/Dense>
                          <algorithm> <cmath> <functional> <map> <memory> <string> <vector>)

foreach(layer IN LISTS PLAYFUL_TEST_LAYERS)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/test_*.cpp)
  foreach(src IN LISTS tests)
    get_filename_component(name ${src} NAME_WE)
    set(target ${layer}_${name})
    add_executable(${target} ${src})
    if(layer MATCHES "^(base|control|render)$")
      target_link_libraries(${target} PRIVATE playful::${layer})
    elseif(layer MATCHES "^(physics|core|analysis)$")
      target_link_libraries(${target} PRIVATE playful::${layer} playful::bodies)
    else()
      target_link_libraries(${target} PRIVATE playful::playful)
    endif()
    target_link_libraries(${target} PRIVATE GTest::gtest GTest::gtest_main)
    # a test may include its layer's internal headers as "<layer>/<header>"
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)
    # the base layer's tests include its internal JSON reader, which needs nlohmann-json, and
    # read gzip files back with zlib's own reader
    if(layer STREQUAL "base")
      target_link_libraries(${target} PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB)
    elseif(layer STREQUAL "output")
      # the checkpoint tests edit checkpoint.json
      target_link_libraries(${target} PRIVATE nlohmann_json::nlohmann_json)
    endif()
    target_compile_definitions(${target} PRIVATE
      PLAYFUL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PLAYFUL_BINARY_DIR="${PROJECT_BINARY_DIR}")
    set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
    playful_warnings(${target})
    if(NOT layer MATCHES "^(base|physics|render)$")
      target_precompile_headers(${target} REUSE_FROM playful_test_pch)
    endif()
    gtest_discover_tests(${target} TEST_PREFIX "${layer}." DISCOVERY_TIMEOUT 60
                         PROPERTIES TIMEOUT 300)
  endforeach()
endforeach()

# end-to-end tests of the programs and the installed package
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/e2e/CMakeLists.txt)
  add_subdirectory(e2e)
endif()
