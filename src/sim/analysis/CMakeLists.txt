# playful::analysis: what a run is measured by: the metrics, the modes observer and its rules,
# the generic window features (Eigen's FFT), the plots' envelope.
file(GLOB PLAYFUL_ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
playful_layer(analysis ${PLAYFUL_ANALYSIS_SOURCES})
target_link_libraries(playful_analysis PUBLIC playful_core PRIVATE playful_base)
