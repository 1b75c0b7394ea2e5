# The raster version of the seed: its GLSL program through OpenGL 3.3 core in a headless EGL
# context (Mesa's surfaceless platform, or the EGL device platform where a GPU driver is present).
# It shares the Scene, meshes, normals and matrices with the tracer; only "rays -> hit" differs.
find_package(OpenGL REQUIRED COMPONENTS EGL)

set(CELRAY_RASTER_SHADERS
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/phong.vert
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/phong.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/toon_preset.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/probe.frag)
set(CELRAY_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
    OUTPUT ${CELRAY_EMBEDDED_SHADERS}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CELRAY_EMBEDDED_SHADERS} "-DINPUTS=${CELRAY_RASTER_SHADERS}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
    DEPENDS ${CELRAY_RASTER_SHADERS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
    COMMENT "Embedding the raster shaders"
    VERBATIM)

add_library(celray_raster
    gl_functions.cpp
    headless_context.cpp
    shader_sources.cpp
    shader_program.cpp
    render_target.cpp
    raster_renderer.cpp
    ${CELRAY_EMBEDDED_SHADERS})
target_include_directories(celray_raster PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(celray_raster
    PUBLIC celray_scene celray_tracer celray_toon glm::glm
    PRIVATE celray_warnings OpenGL::EGL)
