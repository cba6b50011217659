# playful::app: the programs' shared command line (CLI11), one run and its loop, the set-up of a
# program (a body on an arena) and its main.
file(GLOB PLAYFUL_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
playful_layer(app ${PLAYFUL_APP_SOURCES})
target_link_libraries(playful_app PUBLIC playful_output
                      PRIVATE playful_base CLI11::CLI11 Threads::Threads)
# internal headers of the layers below, included as "base/...", "sim/..."
target_include_directories(playful_app PRIVATE ${PROJECT_SOURCE_DIR}/src)
