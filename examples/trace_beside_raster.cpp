// How a program with its own OpenGL toon renderer plugs celray in as its ray-traced back end: it
// hands over the meshes, the model/view/projection matrices and the material uniforms it already
// has, and gets the traced image (with shadows) back as pixels.
//
//   trace_beside_raster OUT.png
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include <celray/celray.hpp>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: trace_beside_raster OUT.png\n");
        return 2;
    }
    using namespace celray;
    try {
        // What the raster program already holds.
        const int width = 640, height = 480;
        const glm::mat4 view = glm::lookAt(glm::vec3(0, 2.5f, 5), glm::vec3(0, 0.6f, 0), glm::vec3(0, 1, 0));
        const glm::mat4 projection = glm::perspective(glm::radians(40.0f), float(width) / float(height), 0.1f, 50.0f);

        Scene scene;
        scene.source = "trace_beside_raster";
        scene.image.width = width;
        scene.image.height = height;
        scene.image.background = glm::vec3(0.9f);
        scene.camera = Camera::fromMatrices(view, projection);
        scene.keyLight().position = glm::vec3(3, 6, 9);  // a point light: the seed's lightPosition (3, 6, 9, 1)

        SceneObject ground;
        ground.mesh = std::make_shared<TriangleMesh>(makeGroundPlane(3.0f, 0.0f, 4));
        ground.material.diffuseColor = glm::vec3(0.7f, 0.7f, 0.6f);
        ground.material.ambientColor = glm::vec3(0.2f);
        scene.objects.push_back(ground);

        SceneObject ball;
        ball.mesh = std::make_shared<TriangleMesh>(makeSphere(glm::vec3(0), 1.0f, 64, 32));
        ball.model = glm::translate(glm::mat4(1.0f), glm::vec3(0, 1.2f, 0)) * glm::scale(glm::mat4(1.0f), glm::vec3(0.7f));
        scene.objects.push_back(ball);

        scene.shadows = true;
        validateScene(scene);
        const Image image = render(scene);
        writeImage(image, argv[1]);
        std::printf("wrote %s (%dx%d)\n", argv[1], image.width, image.height);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "trace_beside_raster: %s\n", e.what());
        return 1;
    }
    return 0;
}
