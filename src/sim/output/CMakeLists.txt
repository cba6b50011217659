# playful::output: what a run writes: series.csv, checkpoint.json, the replay, the frames and the
# video with the brain panel, the gnuplot plots, summary.json. zlib, nlohmann-json, the viewer's
# files from web/.
file(GLOB PLAYFUL_OUTPUT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
playful_layer(output ${PLAYFUL_OUTPUT_SOURCES})
target_link_libraries(playful_output PUBLIC playful_analysis playful_render
                      PRIVATE playful_base nlohmann_json::nlohmann_json ZLIB::ZLIB Threads::Threads)
# internal headers of the layers below, included as "base/...", "sim/..."
target_include_directories(playful_output PRIVATE ${PROJECT_SOURCE_DIR}/src)
# the replay viewer's page and script, embedded from web/ (docs/viewer.md)
set(PLAYFUL_REPLAY_WEB ${CMAKE_CURRENT_BINARY_DIR}/replay_web.cpp)
add_custom_command(
  OUTPUT ${PLAYFUL_REPLAY_WEB}
  COMMAND ${CMAKE_COMMAND} -DOUT=${PLAYFUL_REPLAY_WEB} -DHTML=${PROJECT_SOURCE_DIR}/web/index.html
          -DJS=${PROJECT_SOURCE_DIR}/web/viewer.js -P ${PROJECT_SOURCE_DIR}/cmake/EmbedWeb.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/web/index.html ${PROJECT_SOURCE_DIR}/web/viewer.js
          ${PROJECT_SOURCE_DIR}/cmake/EmbedWeb.cmake
  COMMENT "Embedding the replay viewer")
target_sources(playful_output PRIVATE ${PLAYFUL_REPLAY_WEB})
# three.js' CommonJS build, copied into every replay. scripts/install-web.sh installs it, into
# this build folder's web/ or the source tree's build/web. Found at configure time, it is
# embedded into the library (three_js.cpp, with the assembler's .incbin), so that an installed
# program needs no source tree; else the replay asks for $PLAYFUL_THREE_JS at run time.
set(three_js "${PROJECT_BINARY_DIR}/web/node_modules/three/build/three.cjs")
if(NOT EXISTS "${three_js}")
  set(three_js "${PROJECT_SOURCE_DIR}/build/web/node_modules/three/build/three.cjs")
endif()
set(PLAYFUL_THREE_JS "${three_js}"
    CACHE FILEPATH "three.js' CommonJS build that --replay embeds (build/three.cjs of npm's three)")
if(EXISTS "${PLAYFUL_THREE_JS}")
  set_property(SOURCE three_js.cpp APPEND PROPERTY COMPILE_DEFINITIONS
               PLAYFUL_THREE_JS_FILE="${PLAYFUL_THREE_JS}")
  set_property(SOURCE three_js.cpp APPEND PROPERTY OBJECT_DEPENDS "${PLAYFUL_THREE_JS}")
else()
  message(STATUS "three.js not found at ${PLAYFUL_THREE_JS}: replays need $PLAYFUL_THREE_JS "
                 "(scripts/install-web.sh installs it)")
endif()
