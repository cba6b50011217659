# playful::sim: the experiment loop, recording, metrics, the shared command line and the bundled
# programs' set-ups (programs/).
file(GLOB PLAYFUL_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/programs/*.cpp)
playful_layer(sim ${PLAYFUL_SIM_SOURCES})
target_link_libraries(playful_sim PUBLIC playful_control playful_physics playful_render
                      PRIVATE playful_base CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
# the base layer's internal JSON reader, included as "base/json_reader.hpp"
target_include_directories(playful_sim PRIVATE ${PROJECT_SOURCE_DIR}/src)
# the replay's chunks are compressed with zlib (src/sim/replay.cpp)
target_link_libraries(playful_sim PRIVATE ZLIB::ZLIB)
# the replay viewer's page and script, embedded from web/ (docs/viewer.md)
set(PLAYFUL_REPLAY_WEB ${CMAKE_CURRENT_BINARY_DIR}/replay_web.cpp)
add_custom_command(
  OUTPUT ${PLAYFUL_REPLAY_WEB}
  COMMAND ${CMAKE_COMMAND} -DOUT=${PLAYFUL_REPLAY_WEB} -DHTML=${PROJECT_SOURCE_DIR}/web/index.html
          -DJS=${PROJECT_SOURCE_DIR}/web/viewer.js -P ${PROJECT_SOURCE_DIR}/cmake/EmbedWeb.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/web/index.html ${PROJECT_SOURCE_DIR}/web/viewer.js
          ${PROJECT_SOURCE_DIR}/cmake/EmbedWeb.cmake
  COMMENT "Embedding the replay viewer")
target_sources(playful_sim PRIVATE ${PLAYFUL_REPLAY_WEB})
# three.js' CommonJS build, copied into every replay; scripts/install-web.sh installs it there
# ($PLAYFUL_THREE_JS overrides it at run time)
set(PLAYFUL_THREE_JS "${PROJECT_SOURCE_DIR}/build/web/node_modules/three/build/three.cjs"
    CACHE FILEPATH "three.js' CommonJS build that --replay copies (build/three.cjs of npm's three)")
set_property(SOURCE replay.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             PLAYFUL_THREE_JS="${PLAYFUL_THREE_JS}")
