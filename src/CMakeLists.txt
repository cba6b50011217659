# one static library per layer, each with an alias playful::<layer>; playful::playful is all of them.
function(playful_layer name)
  add_library(playful_${name} STATIC ${ARGN})
  add_library(playful::${name} ALIAS playful_${name})
  set_target_properties(playful_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME playful_${name})
  target_include_directories(playful_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(playful_${name} PUBLIC cxx_std_20)
  playful_warnings(playful_${name})
  # a sanitized library needs its users built the same way, outside projects too: the runtime at
  # link time, and the same flags when compiling the library's inline (Eigen) code
  if(PLAYFUL_SANITIZE)
    target_compile_options(playful_${name} INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(playful_${name} INTERFACE -fsanitize=address,undefined)
  endif()
endfunction()

add_subdirectory(base)
add_subdirectory(control)
add_subdirectory(physics)
add_subdirectory(render)
add_subdirectory(sim)
add_subdirectory(${PROJECT_SOURCE_DIR}/robots ${PROJECT_BINARY_DIR}/robots)
set(PLAYFUL_PROGRAMS ${PLAYFUL_PROGRAMS} PARENT_SCOPE)

add_library(playful INTERFACE)
add_library(playful::playful ALIAS playful)
set_target_properties(playful PROPERTIES EXPORT_NAME playful)
target_link_libraries(playful INTERFACE playful_base playful_control playful_physics playful_render
                      playful_bodies playful_core playful_analysis playful_output playful_app
                      playful_programs)
