# playful::sim: the experiment loop, recording, metrics and the shared command line.
file(GLOB PLAYFUL_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
playful_layer(sim ${PLAYFUL_SIM_SOURCES})
target_link_libraries(playful_sim PUBLIC playful_control playful_physics playful_render
                      PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
