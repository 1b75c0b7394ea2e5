#pragma once
#include <CLI/CLI.hpp>

namespace celray::cli {

// celray render SCENE -o OUT [--size WxH] [--shadows] [--threads N] ...
void addRenderCommand(CLI::App& app, int& exitCode);

}  // namespace celray::cli
