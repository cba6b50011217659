# The playful package's Python files (python/playful/**/*.py), copied into <build>/python/ when
# they change. Both the Python module (python/) and playful-sweep (tools/) need them there: the
# sweep tool imports the package's pure modules (playful.runs, playful.spec, playful.collect)
# whether or not the module is built. playful_python_files() defines the target
# playful_python_files once, in whichever of the two folders comes first.
function(playful_python_files)
  if(TARGET playful_python_files)
    return()
  endif()
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/playful/*.py)
  set(copied)
  foreach(src IN LISTS sources)
    file(RELATIVE_PATH name ${PROJECT_SOURCE_DIR}/python ${src})
    set(dst ${PROJECT_BINARY_DIR}/python/${name})
    add_custom_command(OUTPUT ${dst} COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${dst}
                       DEPENDS ${src} COMMENT "playful: python/${name}")
    list(APPEND copied ${dst})
  endforeach()
  add_custom_target(playful_python_files ALL DEPENDS ${copied})
endfunction()
