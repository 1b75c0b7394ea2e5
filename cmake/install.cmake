# cmake --install BUILD --prefix P installs the celray program, libcelray, the public headers and
# a CMake package, so that an outside project does
#     find_package(celray REQUIRED)
#     target_link_libraries(app PRIVATE celray::celray)
include(CMakePackageConfigHelpers)

install(TARGETS celray RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS celray_library EXPORT celrayTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/toon/include/celray ${PROJECT_SOURCE_DIR}/tracer/include/celray
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

set(CELRAY_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/celray)
install(EXPORT celrayTargets NAMESPACE celray:: DESTINATION ${CELRAY_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/celrayConfig.cmake.in
    ${PROJECT_BINARY_DIR}/celrayConfig.cmake INSTALL_DESTINATION ${CELRAY_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/celrayConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/celrayConfig.cmake ${PROJECT_BINARY_DIR}/celrayConfigVersion.cmake
        DESTINATION ${CELRAY_CMAKE_DIR})
