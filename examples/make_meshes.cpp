// Writes the generated meshes the bundled scenes use; run it to regenerate scenes/meshes.
#include <cstdio>
#include <string>

#include <celray/error.hpp>
#include <celray/procedural_meshes.hpp>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: make_meshes OUTPUT_FOLDER\n");
        return 2;
    }
    const std::string folder = argv[1];
    try {
        using namespace celray;
        writePly(folder + "/sphere.ply", makeSphere(glm::vec3(0.0f), 1.0f, 96, 48));
        writePly(folder + "/torus.ply", makeTorus(glm::vec3(0.0f), 0.7f, 0.28f, 96, 48));
        writePly(folder + "/ground.ply", makeGroundPlane(1.0f, 0.0f, 1), false);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "make_meshes: %s\n", e.what());
        return 1;
    }
    return 0;
}
