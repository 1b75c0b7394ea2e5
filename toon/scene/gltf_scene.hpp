#pragma once
// A glTF file as a scene of its own (`celray render model.glb`).
#include <celray/scene_file.hpp>

namespace celray {

// One object per node instance (so outlines between objects are drawn), the file's camera (the
// first, or options.cameraName) and its first punctual light; without them the bare-mesh framing
// and light rules. Throws Error("<path>: <what>").
LoadedScene loadGltfScene(const std::string& path, const SceneLoadOptions& options);

}  // namespace celray
