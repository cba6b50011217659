# tools that work on what runs wrote: one program per folder tools/<name>/main.cpp, built into
# <build>/bin/<name> and installed with the experiment programs
file(GLOB mains CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/main.cpp)
foreach(src IN LISTS mains)
  get_filename_component(dir ${src} DIRECTORY)
  get_filename_component(name ${dir} NAME)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE playful::playful CLI11::CLI11)
  playful_warnings(${name})
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()

# playful-sweep (Python 3.11, docs/sweeps.md): copied into <build>/bin beside the programs, which
# it finds there, and installed with them
set(sweep_src ${CMAKE_CURRENT_SOURCE_DIR}/playful-sweep/playful-sweep)
set(sweep_bin ${PROJECT_BINARY_DIR}/bin/playful-sweep)
add_custom_command(OUTPUT ${sweep_bin} COMMAND ${CMAKE_COMMAND} -E copy ${sweep_src} ${sweep_bin}
                   DEPENDS ${sweep_src} VERBATIM)
add_custom_target(playful_sweep ALL DEPENDS ${sweep_bin})
install(PROGRAMS ${sweep_src} DESTINATION ${CMAKE_INSTALL_BINDIR})
