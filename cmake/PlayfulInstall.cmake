# install the libraries, headers and a package config so that outside projects can
#   find_package(playful) and link playful::playful
include(CMakePackageConfigHelpers)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/playful DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# the robots' headers, beside their sources in robots/<name>/
install(DIRECTORY ${PROJECT_SOURCE_DIR}/robots/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/playful/robots
        FILES_MATCHING PATTERN "*.hpp")
install(TARGETS playful_base playful_control playful_physics playful_render playful_bodies
                playful_core playful_analysis playful_output playful_app playful_programs playful
        EXPORT playfulTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT playfulTargets NAMESPACE playful:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/playful)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/playfulConfig.cmake.in
  ${PROJECT_BINARY_DIR}/playfulConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/playful)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/playfulConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/playfulConfig.cmake ${PROJECT_BINARY_DIR}/playfulConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/playful)
