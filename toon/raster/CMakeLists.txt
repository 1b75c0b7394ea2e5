# The raster version of the seed: its GLSL program through OpenGL 3.3 core in a headless EGL
# context (Mesa's surfaceless platform, or the EGL device platform where a GPU driver is present).
# It shares the Scene, meshes, normals and matrices with the tracer; only "rays -> hit" differs.
#
# Nothing GL is linked: libEGL.so.1 is opened with dlopen by the first raster context
# (egl_library.hpp), so render, info and --version never map it, and every GL entry point is
# loaded through eglGetProcAddress (gl_functions.hpp), so neither libGL (GLX, X11) nor libOpenGL
# is needed. Headers: libegl-dev and libgl-dev.
find_path(CELRAY_EGL_INCLUDE_DIR EGL/egl.h REQUIRED)
find_path(CELRAY_GLCOREARB_INCLUDE_DIR GL/glcorearb.h REQUIRED)

set(CELRAY_RASTER_SHADERS
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/phong.vert
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/phong.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/toon.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/textured.vert
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/key_light.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/fill_lights.glsl)
set(CELRAY_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
    OUTPUT ${CELRAY_EMBEDDED_SHADERS}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CELRAY_EMBEDDED_SHADERS} "-DINPUTS=${CELRAY_RASTER_SHADERS}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
    DEPENDS ${CELRAY_RASTER_SHADERS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
    COMMENT "Embedding the raster shaders"
    VERBATIM)

celray_library(celray_raster
    egl_library.cpp
    gl_functions.cpp
    headless_context.cpp
    shader_sources.cpp
    shader_program.cpp
    render_target.cpp
    raster_renderer.cpp
    probe_values.cpp
    slot_ranges.cpp
    transparent_order.cpp
    blended_pass.cpp
    frame_uniforms.cpp
    gl_textures.cpp
    toon_model_uniforms.cpp
    ${CELRAY_EMBEDDED_SHADERS})
# GL and EGL headers stay private: nothing above this folder sees them.
target_include_directories(celray_raster SYSTEM PRIVATE ${CELRAY_GLCOREARB_INCLUDE_DIR} ${CELRAY_EGL_INCLUDE_DIR})
target_link_libraries(celray_raster PUBLIC celray_scene celray_image PRIVATE ${CMAKE_DL_LIBS})
