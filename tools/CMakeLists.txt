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
# it finds there, and installed with them. It imports the playful package's pure modules: from
# <build>/python (cmake/PlayfulPythonFiles.cmake copies them there, with or without the Python
# module) and, installed, from a copy of the package in <datadir>/playful/python, whose place the
# installed script is given in its line PACKAGE_DIRS
include(PlayfulPythonFiles)
playful_python_files()
set(sweep_src ${CMAKE_CURRENT_SOURCE_DIR}/playful-sweep/playful-sweep)
set(sweep_bin ${PROJECT_BINARY_DIR}/bin/playful-sweep)
add_custom_command(OUTPUT ${sweep_bin} COMMAND ${CMAKE_COMMAND} -E copy ${sweep_src} ${sweep_bin}
                   DEPENDS ${sweep_src} VERBATIM)
add_custom_target(playful_sweep ALL DEPENDS ${sweep_bin})
add_dependencies(playful_sweep playful_python_files)

set(sweep_package ${CMAKE_INSTALL_DATADIR}/playful/python)
file(RELATIVE_PATH sweep_package_rel ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/playful/python)
file(READ ${sweep_src} sweep_text)
set(sweep_dirs_line "PACKAGE_DIRS = (\"../python\", \"../../python\")")
string(FIND "${sweep_text}" "${sweep_dirs_line}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "tools/playful-sweep/playful-sweep: no line ${sweep_dirs_line}")
endif()
string(REPLACE "${sweep_dirs_line}" "PACKAGE_DIRS = (\"${sweep_package_rel}\",)" sweep_text "${sweep_text}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/installed/playful-sweep "${sweep_text}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${sweep_src})
install(PROGRAMS ${CMAKE_CURRENT_BINARY_DIR}/installed/playful-sweep DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/playful/ DESTINATION ${sweep_package}/playful
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
