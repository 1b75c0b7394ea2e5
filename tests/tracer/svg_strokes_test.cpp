// The SVG strokes (celray/strokes.hpp): a cube's visible edges exactly, a sphere's contour as one
// closed loop on the analytic circle, hidden edges cut away, agreement with the raster line pass on
// real meshes, and the same bytes for any thread count.
#include <algorithm>
#include <cmath>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <celray/framing.hpp>
#include <celray/mesh_loader.hpp>
#include <celray/strokes.hpp>
#include "tests/support/test_support.hpp"
#include "tests/tracer/line_scenes.hpp"

using namespace celray;
using namespace celray::testing;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A flat-shaded cube: four corners of its own per face, each with the face's normal, so every edge
// is a hard shading edge once welded by position.
TriangleMesh flatCube(float half) {
    TriangleMesh mesh;
    mesh.source = "flat cube";
    for (int axis = 0; axis < 3; ++axis)
        for (const float side : {-1.0f, 1.0f}) {
            glm::vec3 n(0.0f);
            n[axis] = side;
            const glm::vec3 u = glm::vec3(n[1] + n[2] != 0.0f ? 1.0f : 0.0f, n[0] != 0.0f ? 1.0f : 0.0f, 0.0f);
            const glm::vec3 v = glm::cross(n, u);
            const auto base = std::uint32_t(mesh.positions.size());
            for (const glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
                mesh.positions.push_back(half * (n + c.x * u + c.y * v));
                mesh.normals.push_back(n);
            }
            // Wound so the face's geometric normal is n.
            const bool outward = glm::dot(glm::cross(u, v), n) > 0.0f;
            mesh.triangles.push_back(outward ? glm::uvec3(base, base + 1, base + 2) : glm::uvec3(base, base + 2, base + 1));
            mesh.triangles.push_back(outward ? glm::uvec3(base, base + 2, base + 3) : glm::uvec3(base, base + 3, base + 2));
        }
    return mesh;
}

std::vector<Stroke> strokesOf(const Scene& scene, int threads = 0) {
    const TraceScene traced(scene);
    RenderOptions options;
    options.threads = threads;
    return visibleStrokes(scene, traced, options);
}

double strokeLength(const Stroke& stroke) {
    double length = 0.0;
    for (std::size_t i = 0; i + 1 < stroke.points.size(); ++i) length += glm::length(stroke.points[i + 1] - stroke.points[i]);
    if (stroke.closed) length += glm::length(stroke.points.front() - stroke.points.back());
    return length;
}

template <typename F>
void forEachSample(const Stroke& stroke, double spacing, F f) {
    const std::size_t n = stroke.points.size(), segments = stroke.closed ? n : n - 1;
    for (std::size_t i = 0; i < segments; ++i) {
        const glm::dvec2 a = stroke.points[i], b = stroke.points[(i + 1) % n];
        const int steps = std::max(1, int(std::ceil(glm::length(b - a) / spacing)));
        for (int s = 0; s < steps; ++s) f(a + (b - a) * ((s + 0.5) / steps), glm::length(b - a) / steps);
    }
}

double lengthOfKind(const std::vector<Stroke>& strokes, StrokeKind kind) {
    double length = 0.0;
    for (const Stroke& s : strokes)
        if (s.kind == kind) length += strokeLength(s);
    return length;
}

// The share of the strokes' length that lies over pixels the raster line pass drew (strength at least
// a half within one pixel of the stroke).
double shareOverLinePixels(const Framebuffer& fb, const std::vector<Stroke>& strokes) {
    double over = 0.0, total = 0.0;
    for (const Stroke& stroke : strokes)
        forEachSample(stroke, 0.25, [&](glm::dvec2 p, double length) {
            total += length;
            const int x = int(std::floor(p.x)), y = int(std::floor(p.y));
            float strongest = 0.0f;
            for (int j = y - 1; j <= y + 1; ++j)
                for (int i = x - 1; i <= x + 1; ++i)
                    if (i >= 0 && j >= 0 && i < fb.width && j < fb.height)
                        strongest = std::max(strongest, fb.lineStrength[std::size_t(j) * std::size_t(fb.width) + std::size_t(i)]);
            if (strongest >= 0.5f) over += length;
        });
    return total > 0.0 ? over / total : 0.0;
}

}  // namespace

TEST(SvgStrokes, CubeDrawsExactlyItsNineVisibleEdges) {
    const Scene scene = lineScene({flatCube(1.0f)}, 400, 300, glm::vec3(3.2f, 2.6f, 4.0f), 2.0f);
    const std::vector<Stroke> strokes = strokesOf(scene);
    // From the (+,+,+) octant the +x, +y and +z faces are seen: their nine edges; the six around
    // them are the contour, the three meeting at the near corner are creases.
    std::vector<std::pair<glm::dvec2, glm::dvec2>> contour, crease;
    for (int axis = 0; axis < 3; ++axis)
        for (const float a : {-1.0f, 1.0f})
            for (const float b : {-1.0f, 1.0f}) {
                // The edge along `axis` at the other two coordinates a, b: seen when either is +1
                // (it bounds a seen face), a crease when both are (it lies between two).
                if (a < 0.0f && b < 0.0f) continue;
                glm::vec3 p(0.0f), q(0.0f);
                p[axis] = -1.0f, q[axis] = 1.0f;
                p[(axis + 1) % 3] = q[(axis + 1) % 3] = a;
                p[(axis + 2) % 3] = q[(axis + 2) % 3] = b;
                (a > 0.0f && b > 0.0f ? crease : contour).push_back({toPixel(scene, p), toPixel(scene, q)});
            }
    ASSERT_EQ(contour.size(), 6u);
    ASSERT_EQ(crease.size(), 3u);
    auto expected = [](const std::vector<std::pair<glm::dvec2, glm::dvec2>>& edges) {
        double length = 0.0;
        for (const auto& [a, b] : edges) length += glm::length(b - a);
        return length;
    };
    EXPECT_NEAR(lengthOfKind(strokes, StrokeKind::Contour), expected(contour), 0.01);
    EXPECT_NEAR(lengthOfKind(strokes, StrokeKind::Crease), expected(crease), 0.01);
    EXPECT_EQ(lengthOfKind(strokes, StrokeKind::Border), 0.0);
    EXPECT_EQ(lengthOfKind(strokes, StrokeKind::Material), 0.0);
    for (const Stroke& stroke : strokes) {
        const auto& edges = stroke.kind == StrokeKind::Contour ? contour : crease;
        forEachSample(stroke, 0.5, [&](glm::dvec2 p, double) {
            double nearest = 1e9;
            for (const auto& [a, b] : edges) nearest = std::min(nearest, distanceToSegment(p, a, b));
            EXPECT_LT(nearest, 0.01) << strokeKindName(stroke.kind) << " stroke off every visible edge at " << p.x << "," << p.y;
        });
    }
    // The contour is one loop around the cube's outline.
    int loops = 0;
    for (const Stroke& s : strokes) loops += s.kind == StrokeKind::Contour && s.closed;
    EXPECT_EQ(loops, 1);
}

TEST(SvgStrokes, SphereContourIsOneClosedLoopOnTheAnalyticCircle) {
    const Scene scene = lineScene({makeSphere(glm::vec3(0.0f), 1.0f, 64, 32)}, 300, 300, glm::vec3(0.3f, 0.8f, 4.0f), 2.0f);
    const std::vector<Stroke> strokes = strokesOf(scene);
    ASSERT_EQ(strokes.size(), 1u) << "a smooth sphere: one contour, no crease";
    const Stroke& contour = strokes.front();
    EXPECT_EQ(contour.kind, StrokeKind::Contour);
    EXPECT_TRUE(contour.closed);
    // The sphere is on the view axis: its outline is a circle about the image centre.
    const double d = glm::length(glm::dvec3(scene.camera.eye));
    const double radius = std::tan(std::asin(1.0 / d)) / std::tan(double(scene.camera.fovy) * kPi / 360.0) * 0.5 * scene.image.height;
    const glm::dvec2 centre(scene.image.width / 2.0, scene.image.height / 2.0);
    for (const glm::dvec2& p : contour.points) EXPECT_NEAR(glm::length(p - centre), radius, 0.01 * radius);
    EXPECT_NEAR(strokeLength(contour), 2.0 * kPi * radius, 0.01 * 2.0 * kPi * radius);
}

TEST(SvgStrokes, HiddenEdgesAreCutAway) {
    // A small cube wholly behind a big one, and a third half behind it.
    TriangleMesh big = flatCube(1.0f), hidden = flatCube(0.3f), half = flatCube(0.3f);
    Scene scene = lineScene({big, hidden, half}, 400, 300, glm::vec3(0.0f, 0.0f, 6.0f), 2.0f);
    scene.objects[1].model = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -2.5f));
    scene.objects[2].model = glm::translate(glm::mat4(1.0f), glm::vec3(1.9f, 0.0f, -2.5f));
    const std::vector<Stroke> strokes = strokesOf(scene);
    double hiddenLength = 0.0, halfLength = 0.0;
    const glm::dvec2 lo = toPixel(scene, glm::vec3(-1.0f, 1.0f, 1.0f)), hi = toPixel(scene, glm::vec3(1.0f, -1.0f, 1.0f));
    for (const Stroke& s : strokes) {
        if (s.object == 1) hiddenLength += strokeLength(s);
        if (s.object != 2) continue;
        halfLength += strokeLength(s);
        // No point of the half-hidden cube's strokes lies inside the big cube's front face.
        for (const glm::dvec2& p : s.points)
            EXPECT_FALSE(p.x > lo.x + 0.05 && p.x < hi.x - 0.05 && p.y > lo.y + 0.05 && p.y < hi.y - 0.05) << p.x << "," << p.y;
    }
    EXPECT_EQ(hiddenLength, 0.0);
    EXPECT_GT(halfLength, 20.0);
}

TEST(SvgStrokes, StrokesLieOnTheRasterLinePassOfRealMeshes) {
    for (const std::string name : {"bunny.ply", "wuson.ply"}) {
        const LoadedMesh loaded = loadMesh(sourceDir() + "/scenes/meshes/" + name);
        Scene scene = lineScene({*loaded.mesh}, 640, 480, glm::vec3(0.0f, 0.0f, 1.0f), 2.0f);
        frameScene(scene, View::ThreeQuarter);
        // The default kinds (the raster finds interior contours as depth lines), then with the contour kind.
        for (const std::uint8_t kinds : {std::uint8_t(kLineDefaultKinds), std::uint8_t(kLineAllKinds)}) {
            scene.lines.kinds = kinds;
            const std::vector<Stroke> strokes = strokesOf(scene);
            const double share = shareOverLinePixels(renderLines(scene), strokes);
            double length = 0.0;
            for (const Stroke& s : strokes) length += strokeLength(s);
            EXPECT_GT(length, 500.0) << name;
            EXPECT_GE(share, 0.9) << name << " kinds " << int(kinds);
            std::printf("%s, kinds %d: %zu strokes, %.0f px, %.1f %% over line pixels\n", name.c_str(), int(kinds), strokes.size(), length,
                        100.0 * share);
        }
    }
}

TEST(SvgStrokes, TheDocumentIsTheSameForAnyThreadCount) {
    const LoadedMesh loaded = loadMesh(sourceDir() + "/scenes/meshes/bunny.ply");
    Scene scene = lineScene({*loaded.mesh, flatCube(0.02f)}, 320, 240, glm::vec3(0.0f, 0.0f, 1.0f), 1.5f);
    frameScene(scene, View::ThreeQuarter);
    const std::string one = svgDocument(scene, strokesOf(scene, 1));
    EXPECT_NE(one.find("<g id=\"contour\""), std::string::npos);
    EXPECT_NE(one.find("viewBox=\"0 0 320 240\""), std::string::npos);
    for (const int threads : {2, 3, 8}) EXPECT_EQ(svgDocument(scene, strokesOf(scene, threads)), one) << threads << " threads";
}

TEST(SvgStrokes, InstancedObjectsDrawWhatBakedOnesDo) {
    // Three objects sharing one mesh, the middle one in front of another: as instances of one BVH or
    // baked into the top level, the same strokes (hits on an instance name its object), the ends cut
    // by an occluder to float rounding (an instance's rays meet it in the mesh's own space).
    const auto cube = std::make_shared<TriangleMesh>(flatCube(0.4f));
    Scene scene = lineScene({}, 320, 240, glm::vec3(2.0f, 1.5f, 4.0f), 2.0f);
    for (const glm::vec3 at : {glm::vec3(-1.0f, 0.0f, 0.0f), glm::vec3(0.2f, 0.1f, 0.9f), glm::vec3(0.0f, 0.0f, 0.0f)}) {
        SceneObject object;
        object.mesh = cube;
        object.model = glm::translate(glm::mat4(1.0f), at);
        scene.objects.push_back(object);
    }
    std::vector<Stroke> strokes[2];
    int k = 0;
    for (const Instancing instancing : {Instancing::Never, Instancing::Always}) {
        BuildOptions build;
        build.instancing = instancing;
        const TraceScene traced(scene, build);
        EXPECT_EQ(traced.instanceCount(), instancing == Instancing::Always ? 3u : 0u);
        strokes[k++] = visibleStrokes(scene, traced);
    }
    ASSERT_EQ(strokes[0].size(), strokes[1].size());
    EXPECT_GT(strokes[0].size(), 5u);
    for (std::size_t i = 0; i < strokes[0].size(); ++i) {
        const Stroke &a = strokes[0][i], &b = strokes[1][i];
        EXPECT_EQ(a.kind, b.kind);
        EXPECT_EQ(a.object, b.object);
        EXPECT_EQ(a.closed, b.closed);
        ASSERT_EQ(a.points.size(), b.points.size()) << i;
        for (std::size_t p = 0; p < a.points.size(); ++p) EXPECT_LT(glm::length(a.points[p] - b.points[p]), 0.05) << i << " " << p;
    }
}

TEST(SvgStrokes, AParallelCameraSeesTheSameNineEdges) {
    Scene scene = lineScene({flatCube(1.0f)}, 300, 300, glm::vec3(3.2f, 2.6f, 4.0f), 2.0f);
    scene.camera = Camera::fromMatrices(glm::lookAt(glm::vec3(3.2f, 2.6f, 4.0f), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f)),
                                        glm::ortho(-2.0f, 2.0f, -2.0f, 2.0f, 0.1f, 20.0f));
    const std::vector<Stroke> strokes = strokesOf(scene);
    // In a parallel view the contour is a hexagon and the creases meet at the near corner's image.
    double crease = 0.0, contour = 0.0;
    for (const Stroke& s : strokes) (s.kind == StrokeKind::Crease ? crease : contour) += strokeLength(s);
    const glm::dvec2 corner = toPixel(scene, glm::vec3(1.0f));
    double expected = 0.0;
    for (const glm::vec3 end : {glm::vec3(-1, 1, 1), glm::vec3(1, -1, 1), glm::vec3(1, 1, -1)})
        expected += glm::length(toPixel(scene, end) - corner);
    EXPECT_NEAR(crease, expected, 0.01);
    EXPECT_NEAR(contour, 2.0 * expected, 0.02);  // each contour edge is parallel to a crease of the same length
}

TEST(SvgStrokes, AMaterialBoundaryIsItsOwnKind) {
    // The cube's +x face in slot 1: its two seen edges to the +y and +z faces are material
    // boundaries, the third crease stays a crease, the outline stays the contour.
    TriangleMesh cube = flatCube(1.0f);
    cube.materialSlots.assign(cube.triangles.size(), 0u);
    cube.materialSlots[2] = cube.materialSlots[3] = 1u;  // the +x face (axis 0, side +1)
    Scene scene = lineScene({cube}, 400, 300, glm::vec3(3.2f, 2.6f, 4.0f), 2.0f);
    scene.objects[0].materials = {Material(), Material()};
    const std::vector<Stroke> strokes = strokesOf(scene);
    const glm::dvec2 corner = toPixel(scene, glm::vec3(1.0f));
    auto edge = [&](glm::vec3 end) { return glm::length(toPixel(scene, end) - corner); };
    EXPECT_NEAR(lengthOfKind(strokes, StrokeKind::Material), edge({1, -1, 1}) + edge({1, 1, -1}), 0.01);
    EXPECT_NEAR(lengthOfKind(strokes, StrokeKind::Crease), edge({-1, 1, 1}), 0.01);
    scene.lines.kinds = kLineOutline | kLineCrease;  // material lines off: those edges are creases again
    const std::vector<Stroke> without = strokesOf(scene);
    EXPECT_EQ(lengthOfKind(without, StrokeKind::Material), 0.0);
    EXPECT_NEAR(lengthOfKind(without, StrokeKind::Crease), edge({1, -1, 1}) + edge({1, 1, -1}) + edge({-1, 1, 1}), 0.01);
}

TEST(SvgStrokes, AnOrthographicCameraDrawsWhatItsMatricesDo) {
    // camera.type "orthographic" (the ray camera's own parallel rays) against the same view handed
    // over as matrices: the nine edges, the same strokes.
    Scene scene = lineScene({flatCube(1.0f)}, 300, 300, glm::vec3(3.2f, 2.6f, 4.0f), 2.0f);
    scene.camera.type = CameraType::Orthographic;
    scene.camera.size = 4.0f;
    const std::vector<Stroke> own = strokesOf(scene);
    Scene matrices = scene;
    matrices.camera = Camera::fromMatrices(scene.camera.view(), scene.camera.projection(300, 300));
    const std::vector<Stroke> handed = strokesOf(matrices);
    const glm::dvec2 corner = toPixel(scene, glm::vec3(1.0f));
    double expected = 0.0;
    for (const glm::vec3 end : {glm::vec3(-1, 1, 1), glm::vec3(1, -1, 1), glm::vec3(1, 1, -1)})
        expected += glm::length(toPixel(scene, end) - corner);
    EXPECT_NEAR(lengthOfKind(own, StrokeKind::Crease), expected, 0.01);
    EXPECT_NEAR(lengthOfKind(own, StrokeKind::Contour), 2.0 * expected, 0.02);
    EXPECT_NEAR(lengthOfKind(handed, StrokeKind::Contour), lengthOfKind(own, StrokeKind::Contour), 0.01);
    EXPECT_NEAR(lengthOfKind(handed, StrokeKind::Crease), lengthOfKind(own, StrokeKind::Crease), 0.01);
}

TEST(SvgStrokes, AnOrthographicSphereContourIsTheCircleOfItsRadius) {
    // Parallel rays: the outline is the great circle across the view, radius / size of the image's
    // height whatever the distance (a perspective eye would see a smaller circle, and farther round).
    Scene scene = lineScene({makeSphere(glm::vec3(0.0f), 1.0f, 64, 32)}, 300, 300, glm::vec3(0.3f, 0.8f, 4.0f), 2.0f);
    scene.camera.type = CameraType::Orthographic;
    scene.camera.size = 3.0f;
    const std::vector<Stroke> strokes = strokesOf(scene);
    ASSERT_EQ(strokes.size(), 1u);
    const Stroke& contour = strokes.front();
    EXPECT_EQ(contour.kind, StrokeKind::Contour);
    EXPECT_TRUE(contour.closed);
    const double radius = 1.0 / 3.0 * scene.image.height;
    const glm::dvec2 centre(scene.image.width / 2.0, scene.image.height / 2.0);
    for (const glm::dvec2& p : contour.points) EXPECT_NEAR(glm::length(p - centre), radius, 0.01 * radius);
    EXPECT_NEAR(strokeLength(contour), 2.0 * kPi * radius, 0.01 * 2.0 * kPi * radius);
}
