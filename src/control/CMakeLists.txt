# playful::control: controllers, self-model, noise. Eigen (and nlohmann-json for saved state) only:
# no ODE, no GL.
file(GLOB PLAYFUL_CONTROL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
playful_layer(control ${PLAYFUL_CONTROL_SOURCES})
target_link_libraries(playful_control PUBLIC Eigen3::Eigen
                      PRIVATE nlohmann_json::nlohmann_json playful_base)
# the base layer's internal JSON reader, included as "base/json_reader.hpp"
target_include_directories(playful_control PRIVATE ${PROJECT_SOURCE_DIR}/src)
