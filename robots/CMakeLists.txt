# One folder per robot: robots/<name>/<name>.hpp and <name>.cpp are its body (physics code,
# namespace playful::physics), compiled into playful::bodies. The headers are included as
# "playful/robots/<name>/<name>.hpp": the build tree links include/playful/robots to this folder,
# and cmake --install copies the headers there.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/include/playful)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/include/playful/robots SYMBOLIC)

file(GLOB robot_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
set(PLAYFUL_BODY_SOURCES)
foreach(dir IN LISTS robot_dirs)
  get_filename_component(name ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/${name}.cpp)
    list(APPEND PLAYFUL_BODY_SOURCES ${dir}/${name}.cpp)
  endif()
endforeach()
playful_layer(bodies ${PLAYFUL_BODY_SOURCES})
target_include_directories(playful_bodies PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>)
target_link_libraries(playful_bodies PUBLIC playful_physics)
