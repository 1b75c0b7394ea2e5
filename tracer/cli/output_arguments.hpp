#pragma once
// The output options of the commands that write an image (render, raster): --alpha,
// --color-space and --filter, which override the scene's image block (scenes/README.md, "image").
#include <string>

#include <CLI/CLI.hpp>

#include <celray/image_file.hpp>
#include <celray/scene.hpp>

namespace celray::cli {

struct OutputArguments {
    bool alpha = false;       // --alpha
    std::string colorSpace;   // --color-space raw|srgb; empty: the scene's
    std::string filter;       // --filter TYPE[:WIDTH]; empty: the scene's
};

void addOutputArguments(CLI::App& command, OutputArguments& args);

// Applies the options to the scene; throws UsageError naming the option on a bad value.
void applyOutputArguments(const OutputArguments& args, Scene& scene);

// How the command writes the scene's image (alpha, colour space).
ImageEncoding imageEncoding(const Scene& scene);

}  // namespace celray::cli
