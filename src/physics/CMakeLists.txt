# playful::physics: world, shapes, joints, servos, robots, bodies, arenas. The only layer that
# includes ODE.
file(GLOB PLAYFUL_PHYSICS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/bodies/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/arenas/*.cpp)
playful_layer(physics ${PLAYFUL_PHYSICS_SOURCES})
target_link_libraries(playful_physics PRIVATE PkgConfig::ODE)
