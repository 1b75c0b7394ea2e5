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
// starts with the file it is about.
#include <celray/camera.hpp>
#include <celray/compare.hpp>
#include <celray/compare_metrics.hpp>
#include <celray/error.hpp>
#include <celray/framing.hpp>
#include <celray/image.hpp>
#include <celray/image_file.hpp>
#include <celray/material.hpp>
#include <celray/mesh.hpp>
#include <celray/mesh_info.hpp>
#include <celray/mesh_loader.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/raster.hpp>
#include <celray/scene.hpp>
#include <celray/scene_blocks.hpp>
#include <celray/scene_file.hpp>
#include <celray/scene_validation.hpp>
#include <celray/toon_preset.hpp>
#include <celray/toon_ramp.hpp>
#include <celray/trace.hpp>
#include <celray/version.hpp>
