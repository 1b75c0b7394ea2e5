// The README's "Use it from your code" program: a scene file in, the traced image, the raster
// version and their comparison out.
//
//   quick_start SCENE.json OUTPUT_FOLDER
#include <cstdio>
#include <string>

#include <celray/celray.hpp>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: quick_start SCENE.json OUTPUT_FOLDER\n");
        return 2;
    }
    const std::string folder = argv[2];
    try {
        celray::Scene scene = celray::loadScene(argv[1]);        // throws celray::Error with the one-line message
        celray::Image image = celray::render(scene);             // traced, with the scene's own settings
        celray::writeImage(image, folder + "/trace.png");
        celray::Image raster = celray::renderRaster(scene);      // the raster version
        celray::writeImage(raster, folder + "/raster.png");
        celray::CompareResult result = celray::compare(scene);   // result.unexplained, result.passed()
        std::printf("celray %s: %dx%d, %zu pixels unexplained: %s\n", celray::version(), image.width, image.height,
                    result.unexplained, result.passed() ? "passed" : "failed");
        return result.passed() ? 0 : 1;
    } catch (const celray::Error& e) {
        std::fprintf(stderr, "quick_start: %s\n", e.what());
        return 1;
    }
}
