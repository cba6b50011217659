# playful::physics: world, shapes, joints, servos, robots, arenas. The only layer that includes
# ODE (the bodies in robots/ use it through its headers).
file(GLOB PLAYFUL_PHYSICS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/arenas/*.cpp)
playful_layer(physics ${PLAYFUL_PHYSICS_SOURCES})
target_link_libraries(playful_physics PRIVATE PkgConfig::ODE)
