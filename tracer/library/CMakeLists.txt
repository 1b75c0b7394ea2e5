# celray::celray, the library a host program links (find_package(celray)). One shared library made
# of every layer below the command line, so a host needs only the public headers (<celray/...>)
# and GLM: Embree, OpenGL/EGL, OpenMesh, OpenImageIO, TBB and JSON stay behind it.
#
# The layers are static archives; they are linked whole (not just the members the library itself
# references) so that every public function is in the shared library.
set(CELRAY_LIBRARY_LAYERS celray_base celray_shading celray_mesh celray_scene celray_image celray_raster
    celray_embree celray_compare)
file(GLOB CELRAY_PUBLIC_HEADERS CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/toon/include/celray/*.hpp ${PROJECT_SOURCE_DIR}/tracer/include/celray/*.hpp)
add_library(celray_library SHARED ${CELRAY_PUBLIC_HEADERS})
add_library(celray::celray ALIAS celray_library)
set_target_properties(celray_library PROPERTIES
    OUTPUT_NAME celray
    EXPORT_NAME celray
    LINKER_LANGUAGE CXX
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
set(whole)
foreach(layer IN LISTS CELRAY_LIBRARY_LAYERS)
  list(APPEND whole $<TARGET_FILE:${layer}>)
endforeach()
target_link_options(celray_library PRIVATE -Wl,--whole-archive ${whole} -Wl,--no-whole-archive)
# The layers again, for their own dependencies (and build order); their members are already in.
target_link_libraries(celray_library PRIVATE ${CELRAY_LIBRARY_LAYERS})
target_link_libraries(celray_library PUBLIC glm::glm)
target_include_directories(celray_library PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/toon/include>
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/tracer/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(celray_library PUBLIC cxx_std_17)
