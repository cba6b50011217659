# playful::sim: the experiment loop, recording, metrics, the shared command line and the bundled
# programs' set-ups (programs/).
file(GLOB PLAYFUL_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/programs/*.cpp)
playful_layer(sim ${PLAYFUL_SIM_SOURCES})
target_link_libraries(playful_sim PUBLIC playful_control playful_physics playful_render
                      PRIVATE playful_base CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
# the base layer's internal JSON reader, included as "base/json_reader.hpp"
target_include_directories(playful_sim PRIVATE ${PROJECT_SOURCE_DIR}/src)
