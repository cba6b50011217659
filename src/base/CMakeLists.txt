# playful::base: the bottom layer: starting programs, atomic, gzip and whole-file I/O, the checked
# JSON reader of saved state. Standard library and POSIX only (zlib for gzip, nlohmann-json for the
# JSON reader).
file(GLOB PLAYFUL_BASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
playful_layer(base ${PLAYFUL_BASE_SOURCES})
# the JSON reader's header is internal: src/base/json_reader.hpp, included as "base/..."
target_include_directories(playful_base PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(playful_base PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB Threads::Threads)
