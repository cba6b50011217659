# playful::render: draws a Scene offscreen (OSMesa, or EGL surfaceless), writes PNG, pipes video
# to the ffmpeg program. No ODE.
file(GLOB PLAYFUL_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT PLAYFUL_WITH_EGL)
  list(FILTER PLAYFUL_RENDER_SOURCES EXCLUDE REGEX "egl_.*\\.cpp$")
endif()
playful_layer(render ${PLAYFUL_RENDER_SOURCES})
target_link_libraries(playful_render PRIVATE PkgConfig::OSMESA PNG::PNG)
if(PLAYFUL_WITH_EGL)
  target_link_libraries(playful_render PRIVATE PkgConfig::EGL)
  target_compile_definitions(playful_render PUBLIC PLAYFUL_HAVE_EGL=1)
endif()
