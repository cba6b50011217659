# libFuzzer targets over the parsers of user input (needs clang; configure with PLAYFUL_FUZZ=ON,
# see scripts/fuzz.sh). The library itself is built with coverage and AddressSanitizer by the
# top-level CMakeLists when PLAYFUL_FUZZ is on.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PLAYFUL_FUZZ needs clang (e.g. CXX=clang++-14 CC=clang-14)")
endif()

foreach(target fuzz_params fuzz_restore)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE playful::sim)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  playful_warnings(${target})
endforeach()
