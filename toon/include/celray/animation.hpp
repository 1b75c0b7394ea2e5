#pragma once
// A loaded scene's glTF animation (LoadedScene::animation, <celray/scene_file.hpp>) for a host: what
// it is, and the scene posed at a time of it, as `celray render --frame K` poses frame K.
#include <string>

#include <celray/scene.hpp>

namespace celray {

struct SceneAnimation;

// A scene at `seconds` of its glTF animation: the animated objects' models, and a bare glTF
// scene's camera and lights (the camera only while it is the one the file placed), set in
// `scene`; everything else is left as it is. Frame K of a sequence is seconds (K - 1) / fps.
void poseSceneAt(const SceneAnimation& animation, double seconds, Scene& scene);

// What an animation is, for a host to show and to step through.
struct AnimationSummary {
    std::string name;       // the animation played (the first animated file's)
    double duration = 0.0;  // seconds, the longest played
    double fps = 0.0;       // the scene file's "fps"; 0: not given (celray's default is 24)
};
AnimationSummary summarizeAnimation(const SceneAnimation& animation);

}  // namespace celray
