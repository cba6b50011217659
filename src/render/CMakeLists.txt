# playful::render: draws a Scene offscreen (OSMesa, or EGL surfaceless), writes PNG, pipes video
# to the ffmpeg program. No ODE.
file(GLOB PLAYFUL_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT PLAYFUL_WITH_EGL)
  list(FILTER PLAYFUL_RENDER_SOURCES EXCLUDE REGEX "egl_.*\\.cpp$")
endif()
playful_layer(render ${PLAYFUL_RENDER_SOURCES})
# OSMesa and EGL are opened at the first context (library.cpp): only their headers are used here,
# so that a program that never renders never loads them (nor Mesa and LLVM behind them)
target_include_directories(playful_render PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(playful_render PRIVATE playful_base PNG::PNG ${CMAKE_DL_LIBS})
if(PLAYFUL_WITH_EGL)
  target_include_directories(playful_render PRIVATE ${EGL_INCLUDE_DIRS})
  target_compile_definitions(playful_render PUBLIC PLAYFUL_HAVE_EGL=1)
endif()
