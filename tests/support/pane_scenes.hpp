#pragma once
// Horizontal semi-transparent panes seen from straight above, the light above them: the scenes
// the opacity tests of both back ends composite analytically.
#include <vector>

#include <glm/glm.hpp>

#include <celray/scene.hpp>

namespace celray::testing {

struct Pane {
    float height;
    glm::vec3 color;
    float opacity;
};

// A square pane of that height, colour and opacity (ambient a quarter of the colour).
SceneObject paneObject(const Pane& pane, float halfSize = 1.0f);

// size x size pixels, the panes filling the middle of the view, a directional light from above.
Scene panesFromAbove(const std::vector<Pane>& list, int size, bool alpha);

}  // namespace celray::testing
