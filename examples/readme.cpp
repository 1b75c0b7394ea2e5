#include <celray/celray.hpp>
int main() {
    celray::Scene scene = celray::loadScene("scene.json");   // throws celray::Error with the one-line message
    celray::Image image = celray::render(scene);             // traced, with the scene's own settings
    celray::writeImage(image, "out.png");
    celray::Image raster = celray::renderRaster(scene);      // the raster version
    celray::CompareResult result = celray::compare(scene);   // result.unexplained, result.passed()
}
