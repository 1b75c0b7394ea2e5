#pragma once
// The raster version of a scene: the seed's GLSL program (phong.vert / phong.frag) drawn by OpenGL
// 3.3 core in a headless EGL context. It consumes the same Scene as the tracer (meshes, vertex
// normals, model matrices, Camera::view() and Camera::projection()), so only "rays -> hit" differs.
//
//     celray::Image raster = celray::renderRaster(scene);
//
// On a machine without a GPU this is Mesa's llvmpipe; no window or X server is needed.
#include <string>

#include <celray/image.hpp>
#include <celray/scene.hpp>

namespace celray {

// Which EGL route to the GL context.
enum class GlPlatform {
    Auto,         // a hardware EGL device if one works, else Mesa's surfaceless platform
    Device,       // EGL devices only (hardware first, then Mesa's software device)
    Surfaceless,  // Mesa's surfaceless platform only
};

struct RasterOptions {
    GlPlatform platform = GlPlatform::Auto;
    // A folder with phong.vert and phong.frag of the seed's interface; empty: the built-in shaders
    // for the scene's ToonPreset (the seed's own files when the preset is the seed's).
    std::string shaderFolder;
    // Also build the probe pass, which the comparison uses.
    bool probe = false;
};

// One frame at scene.image's size, scene.image.samples^2 MSAA samples (clamped to the driver's
// limit), as RGBA8 read back from OpenGL (alpha 1). Throws Error on EGL/GL failure (naming the call
// and its code), on shaders that do not compile or link (with the driver's log), or an invalid scene.
Image renderRaster(const Scene& scene, const RasterOptions& options = {});

}  // namespace celray
