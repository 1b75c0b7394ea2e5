#pragma once
// celray's public API in one include. A host program links celray::celray (find_package(celray))
// and sees only these headers: no Embree, OpenGL/EGL, OpenMesh or OpenImageIO type appears in them.
//
//     celray::Scene scene = celray::loadScene("scene.json");   // or build one in code (scene.hpp)
//     celray::Image image = celray::render(scene);             // traced, with the scene's own settings
//     celray::writeImage(image, "out.png");
//     celray::Image raster = celray::renderRaster(scene);      // the raster version (GLSL via EGL)
//     celray::CompareResult result = celray::compare(scene);   // result.unexplained, result.passed()
//
// Every function reports what a user got wrong as celray::Error, whose message is one line that
// starts with the file it is about. The headers, one concept each, are listed in
// tracer/library/README.md; tests/package checks that this one includes all of them.
#include <celray/error.hpp>
#include <celray/version.hpp>

// The scene: its data, where it comes from, and its checks.
#include <celray/camera.hpp>
#include <celray/framing.hpp>
#include <celray/turntable.hpp>
#include <celray/animation.hpp>
#include <celray/lights.hpp>
#include <celray/lines.hpp>
#include <celray/material.hpp>
#include <celray/mesh.hpp>
#include <celray/mesh_info.hpp>
#include <celray/mesh_loader.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/scene.hpp>
#include <celray/scene_file.hpp>
#include <celray/scene_validation.hpp>
#include <celray/parameter_table.hpp>
#include <celray/parameters.hpp>
#include <celray/toon_ao.hpp>
#include <celray/toon_model.hpp>
#include <celray/toon_preset.hpp>
#include <celray/toon_ramp.hpp>

// Outputs.
#include <celray/aov_passes.hpp>
#include <celray/channel_image.hpp>
#include <celray/image.hpp>
#include <celray/plane_allocator.hpp>
#include <celray/image_file.hpp>
#include <celray/image_tile_file.hpp>
#include <celray/image_output.hpp>

// The back ends, their comparison and the render passes.
#include <celray/aovs.hpp>
#include <celray/compare.hpp>
#include <celray/compare_metrics.hpp>
#include <celray/raster.hpp>
#include <celray/trace.hpp>
#include <celray/strokes.hpp>
