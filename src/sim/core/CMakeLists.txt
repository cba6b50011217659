# playful::core: the experiment loop (sense, noise, control, act, physics, observers), the hooks
# at named points of its step, the brains and the mechanisms (reward, teaching, behaviour memory).
# Eigen through control, ODE through physics, and nothing else.
file(GLOB PLAYFUL_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
playful_layer(core ${PLAYFUL_CORE_SOURCES})
target_link_libraries(playful_core PUBLIC playful_control playful_physics PRIVATE playful_base)
