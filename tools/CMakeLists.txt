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
