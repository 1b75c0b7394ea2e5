#include "toon/raster/raster_renderer.hpp"

#include <celray/scene_validation.hpp>
#include <chrono>
#include <algorithm>
#include <climits>
#include <map>

#include "toon/image/framebuffer.hpp"
#include "toon/raster/embedded_shaders.hpp"
#include "toon/raster/key_light_uniforms.hpp"
#include "toon/raster/gl_textures.hpp"
#include "toon/raster/headless_context.hpp"
#include "toon/raster/render_target.hpp"
#include "toon/raster/shader_program.hpp"
#include "toon/raster/shader_sources.hpp"
#include "toon/raster/probe_values.hpp"
#include "toon/raster/slot_ranges.hpp"
#include "toon/raster/toon_model_uniforms.hpp"
#include "toon/raster/blended_pass.hpp"
#include "toon/raster/frame_uniforms.hpp"
#include "toon/raster/uniform_writer.hpp"
#include <celray/error.hpp>
#include "toon/base/timing.hpp"
#include "toon/shading/material_fields.hpp"

namespace celray::raster {

namespace {
struct GpuMesh {
    GLuint positions = 0, normals = 0, indices = 0;
    GLuint texcoords = 0;  // only for a mesh with texture coordinates that a textured material uses
    GLsizei indexCount = 0;
    std::vector<SlotRange> ranges;             // the index buffer's triangles grouped by slot
    std::vector<std::uint32_t> meshTriangle;   // uploaded triangle -> the mesh's; empty: the same
};

}  // namespace

struct RasterRenderer::Impl {
    Scene scene;
    RasterOptions options;
    std::unique_ptr<HeadlessContext> context;
    std::unique_ptr<ShaderProgram> colorProgram, probeProgram;
    // Textured draws only (textured.vert/.frag); null when no object is textured.
    std::unique_ptr<ShaderProgram> texturedProgram;
    std::unique_ptr<GlTextures> textures;
    std::vector<GLuint> texturedVaos;
    // The texture of each object's material slots (0: none), one entry for an object without slots.
    std::vector<std::vector<GLuint>> objectTextures;
    std::vector<GpuMesh> meshes;
    std::vector<std::size_t> meshOfObject;
    std::vector<GLuint> colorVaos, probeVaos;  // one per mesh
    std::unique_ptr<RenderTarget> colorTarget, probeTarget;
    std::vector<GLuint> sortedIndices;  // per mesh, the blended pass's triangles (0: none yet)
    RasterSetup setup;

    const GlFunctions& gl() const { return context->gl(); }

    void upload() {
        std::map<const TriangleMesh*, std::size_t> slot;
        for (const SceneObject& object : scene.objects) {
            const TriangleMesh* mesh = object.mesh.get();
            if (!mesh) throw fileError(scene.source, "an object has no mesh");
            auto [it, inserted] = slot.emplace(mesh, meshes.size());
            meshOfObject.push_back(it->second);
            if (!inserted) continue;
            if (mesh->triangleCount() > std::size_t(INT_MAX / 3))
                throw fileError(mesh->source, "too many triangles for one OpenGL draw call");
            GpuMesh gpu;
            gpu.indexCount = GLsizei(mesh->triangleCount() * 3);
            SlotOrder order = groupBySlot(*mesh);
            gpu.ranges = std::move(order.ranges);
            gpu.meshTriangle = std::move(order.meshTriangle);
            const std::vector<glm::uvec3>& triangles = order.triangles.empty() ? mesh->triangles : order.triangles;
            gl().GenBuffers(1, &gpu.positions);
            gl().GenBuffers(1, &gpu.normals);
            gl().GenBuffers(1, &gpu.indices);
            meshes.push_back(std::move(gpu));
            const GpuMesh& uploaded = meshes.back();
            gl().BindBuffer(GL_ARRAY_BUFFER, uploaded.positions);
            gl().BufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh->positions.size() * sizeof(glm::vec3)), mesh->positions.data(), GL_STATIC_DRAW);
            gl().BindBuffer(GL_ARRAY_BUFFER, uploaded.normals);
            gl().BufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh->normals.size() * sizeof(glm::vec3)), mesh->normals.data(), GL_STATIC_DRAW);
            // Buffers are typeless: filling the index buffer through the array target keeps this
            // independent of which vertex array is bound (the element binding belongs to one).
            static_assert(sizeof(glm::uvec3) == 3 * sizeof(GLuint), "triangles are three packed 32-bit indices");
            gl().BindBuffer(GL_ARRAY_BUFFER, uploaded.indices);
            gl().BufferData(GL_ARRAY_BUFFER, GLsizeiptr(triangles.size() * sizeof(glm::uvec3)), triangles.data(), GL_STATIC_DRAW);
            if (!mesh->texcoords.empty() && mesh->texcoords.size() == mesh->positions.size()) {
                gl().GenBuffers(1, &meshes.back().texcoords);
                gl().BindBuffer(GL_ARRAY_BUFFER, meshes.back().texcoords);
                gl().BufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh->texcoords.size() * sizeof(glm::vec2)), mesh->texcoords.data(), GL_STATIC_DRAW);
            }
            gl().BindBuffer(GL_ARRAY_BUFFER, 0);
            gl().check("glBufferData (vertex and index buffers)");
        }
    }

    std::vector<GLuint> makeVertexArrays(const ShaderProgram& program) {
        std::vector<GLuint> vaos(meshes.size(), 0);
        gl().GenVertexArrays(GLsizei(vaos.size()), vaos.data());
        const GLint position = program.attribute("vertexPosition");
        const GLint normal = program.attribute("vertexNormal");
        const GLint texcoord = program.attribute("vertexTexcoord");
        if (position < 0)
            throw Error(program.name() + ": the program has no active input vertexPosition (the seed's vertex shader interface)");
        for (std::size_t m = 0; m < meshes.size(); ++m) {
            gl().BindVertexArray(vaos[m]);
            gl().BindBuffer(GL_ARRAY_BUFFER, meshes[m].positions);
            gl().VertexAttribPointer(GLuint(position), 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
            gl().EnableVertexAttribArray(GLuint(position));
            if (normal >= 0) {
                gl().BindBuffer(GL_ARRAY_BUFFER, meshes[m].normals);
                gl().VertexAttribPointer(GLuint(normal), 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
                gl().EnableVertexAttribArray(GLuint(normal));
            }
            if (texcoord >= 0 && meshes[m].texcoords) {
                gl().BindBuffer(GL_ARRAY_BUFFER, meshes[m].texcoords);
                gl().VertexAttribPointer(GLuint(texcoord), 2, GL_FLOAT, GL_FALSE, sizeof(glm::vec2), nullptr);
                gl().EnableVertexAttribArray(GLuint(texcoord));
            }
            gl().BindBuffer(GL_ELEMENT_ARRAY_BUFFER, meshes[m].indices);
            gl().BindVertexArray(0);
            gl().check("vertex array setup (glVertexAttribPointer)");
        }
        return vaos;
    }

    // Which draws are textured: a material with a texture on a mesh with texture coordinates (the
    // tracer's rule, texture_shading.cpp). With the user's own shaders nothing is: their program
    // has no texture input to feed.
    void setUpTextures(bool ownShaders) {
        objectTextures.assign(scene.objects.size(), {});
        for (std::size_t i = 0; i < scene.objects.size(); ++i) {
            const SceneObject& object = scene.objects[i];
            const std::uint32_t slots = object.hasMaterialSlots() ? object.mesh->slotCount() : 1;
            for (std::uint32_t s = 0; s < slots && meshes[meshOfObject[i]].texcoords; ++s) {
                const TextureRef& texture = object.materialFor(s).diffuseTexture;
                if (texture.empty()) continue;
                if (ownShaders) {
                    setup.notes.push_back("textures are not drawn with --raster-shaders (the program has no texture input)");
                    objectTextures.assign(scene.objects.size(), {});
                    return;
                }
                if (!textures) textures = std::make_unique<GlTextures>(gl());
                objectTextures[i].resize(slots, 0);
                objectTextures[i][s] = textures->get(texture);
            }
        }
        if (!textures) return;
        texturedProgram = std::make_unique<ShaderProgram>(gl(), ShaderSource{"built-in textured.vert", embedded::textured_vert},
                                                          texturedFragmentShader(scene.toon));
        texturedVaos = makeVertexArrays(*texturedProgram);
    }

    void setFrameUniforms(const UniformWriter& u) const { setSceneUniforms(u, scene); }
    static void setMaterial(const UniformWriter& u, const Material& material) {
        forEachMember(kMaterialFields, material, [&](const Field<Material>& f, const auto& value) { u.set(f.key, value); });
    }

    // `count` triangles of object i's slot from triangle `first` of its mesh's index buffer (or of `elements`).
    void drawRange(const ShaderProgram& program, const std::vector<GLuint>& vaos, bool textured, const ShaderProgram*& current,
                   std::size_t i, std::uint32_t slot, std::uint32_t first, GLsizei count, GLuint elements = 0) const {
        const SceneObject& object = scene.objects[i];
        const GLuint texture = textured && slot < objectTextures[i].size() ? objectTextures[i][slot] : 0;
        const ShaderProgram& use = texture ? *texturedProgram : program;
        if (&use != current) {
            gl().UseProgram(use.id());
            current = &use;
        }
        const UniformWriter u(gl(), use);
        u.set("modelMatrix", object.model);
        u.set("objectIndex", unsigned(i));
        gl().BindVertexArray((texture ? texturedVaos : vaos)[meshOfObject[i]]);
        if (elements) gl().BindBuffer(GL_ELEMENT_ARRAY_BUFFER, elements);
        if (texture) {
            gl().ActiveTexture(GL_TEXTURE0);
            gl().BindTexture(GL_TEXTURE_2D, texture);
        }
        setMaterial(u, object.materialFor(slot));
        const ToonModel* model = scene.toonModelOf(object, slot);
        const ToonModel*& held = modelSet[&use == texturedProgram.get() ? 1 : 0];
        if (model && model != held) {
            setToonModelUniforms(u, *model);
            held = model;
        }
        // gl_PrimitiveID counts from 0 in each draw; the probe adds where the range starts.
        u.set("primitiveBase", first);
        gl().DrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, reinterpret_cast<const void*>(std::uintptr_t(first) * sizeof(glm::uvec3)));
        gl().check("glDrawElements");
    }

    const ShaderProgram* beginDraws(const ShaderProgram& program, bool textured) const {
        if (textured && texturedProgram) {
            gl().UseProgram(texturedProgram->id());
            const UniformWriter t(gl(), *texturedProgram);
            setFrameUniforms(t);
            t.set("diffuseTexture", 0);
        }
        gl().UseProgram(program.id());
        gl().check("glUseProgram");
        setFrameUniforms(UniformWriter(gl(), program));
        // Each program now holds the scene's model, until a draw whose object or material has
        // its own (Scene::toonModelOf) sets that one (drawRange).
        const ToonModel* sceneModel = scene.toon.model ? &*scene.toon.model : nullptr;
        modelSet[0] = modelSet[1] = sceneModel;
        return &program;
    }
    mutable const ToonModel* modelSet[2] = {nullptr, nullptr};  // the model the uniforms of program, texturedProgram hold

    // textured: the colour pass, whose textured draws switch to the textured program (the probe
    // pass draws everything with its own). opaqueOnly: the colour pass leaves semi-transparent
    // materials to the blended pass (drawTransparent); the probe sees the nearest surface of any.
    void drawObjects(const ShaderProgram& program, const std::vector<GLuint>& vaos, bool textured = false, bool opaqueOnly = false) const {
        const ShaderProgram* current = beginDraws(program, textured);
        for (std::size_t i = 0; i < scene.objects.size(); ++i) {
            const SceneObject& object = scene.objects[i];
            const GpuMesh& mesh = meshes[meshOfObject[i]];
            if (mesh.indexCount == 0) continue;
            const auto drawn = [&](std::uint32_t slot) { return !opaqueOnly || !(object.materialFor(slot).opacity < 1.0f); };
            if (!object.hasMaterialSlots()) {
                if (drawn(0)) drawRange(program, vaos, textured, current, i, 0, 0, mesh.indexCount);
                continue;
            }
            for (const SlotRange& range : mesh.ranges)
                if (drawn(range.slot)) drawRange(program, vaos, textured, current, i, range.slot, range.first, GLsizei(range.count * 3));
        }
        gl().BindVertexArray(0);
        gl().BindTexture(GL_TEXTURE_2D, 0);
    }

    void drawTransparent() {
        const ShaderProgram* current = nullptr;
        const auto draw = [&](const TransparentDraw& d, GLuint elements) {
            if (!current) current = beginDraws(*colorProgram, true);
            drawRange(*colorProgram, colorVaos, true, current, d.object, d.slot, d.first, GLsizei(d.count * 3), elements);
        };
        // The element buffer belongs to each vertex array: give every one its mesh's own back.
        const auto restore = [&] {
            for (const std::vector<GLuint>* vaos : {&colorVaos, &texturedVaos})
                for (std::size_t m = 0; m < vaos->size(); ++m) {
                    gl().BindVertexArray((*vaos)[m]);
                    gl().BindBuffer(GL_ELEMENT_ARRAY_BUFFER, meshes[m].indices);
                }
            gl().BindVertexArray(0);
            gl().BindTexture(GL_TEXTURE_2D, 0);
        };
        drawBlendedPass(gl(), sortTransparentTriangles(scene, scene.camera.view(), meshOfObject, meshes.size()), sortedIndices, draw, restore);
    }
};

RasterRenderer::RasterRenderer(const Scene& scene, const RasterOptions& options) : impl_(std::make_unique<Impl>()) {
    Impl& s = *impl_;
    s.scene = scene;
    s.options = options;
    auto start = std::chrono::steady_clock::now();
    s.context = std::make_unique<HeadlessContext>(options.platform);
    s.setup.contextSeconds = secondsSince(start);
    const GlFunctions& gl = s.gl();

    start = std::chrono::steady_clock::now();
    const ShaderPair shaders = options.shaderFolder.empty() ? builtinShaders(scene.toon, scene.fillLightCount() > 0 || keyLightScales(scene.keyLight()) || scene.camera.parallel()) : loadShaderFolder(options.shaderFolder);
    s.colorProgram = std::make_unique<ShaderProgram>(gl, shaders.vertex, shaders.fragment);
    s.setup.colorProgram = s.colorProgram->name();
    if (options.probe) {
        // The probe runs the colour pass's vertex shader, so its coverage is that of the user's
        // program; one without the seed's outputs cannot feed it, and the built-in one stands in.
        std::string fallback;
        if (!declaresSeedOutputs(shaders.vertex)) {
            fallback = "it does not declare the seed's outputs fragPosition, fragNormal and lightVSPosition";
        } else {
            try {
                s.probeProgram = std::make_unique<ShaderProgram>(gl, shaders.vertex, probeFragmentShader());
            } catch (const Error& e) {
                fallback = "it does not link with the probe: " + std::string(e.what()).substr(0, 300);
            }
        }
        if (!s.probeProgram) {
            s.setup.notes.push_back("the probe pass (coverage, bands) uses the built-in vertex shader instead of " +
                                    shaders.vertex.name + ": " + fallback);
            s.probeProgram = std::make_unique<ShaderProgram>(gl, builtinShaders(scene.toon).vertex, probeFragmentShader());
        }
        s.setup.probeProgram = s.probeProgram->name();
    }
    s.setup.compileSeconds = secondsSince(start);

    start = std::chrono::steady_clock::now();
    s.upload();
    s.colorVaos = s.makeVertexArrays(*s.colorProgram);
    if (s.probeProgram) s.probeVaos = s.makeVertexArrays(*s.probeProgram);
    s.setUpTextures(!options.shaderFolder.empty());
    GLint maxSize = 0, maxViewport[2] = {0, 0};
    gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    gl.GetIntegerv(GL_MAX_VIEWPORT_DIMS, maxViewport);
    gl.check("glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE)");
    const int limit = std::min(maxSize, std::min(maxViewport[0], maxViewport[1]));
    if (scene.image.width > limit || scene.image.height > limit)
        throw fileError(scene.source, "image: " + std::to_string(scene.image.width) + "x" + std::to_string(scene.image.height) +
                                          " is larger than this OpenGL driver's limit of " + std::to_string(limit) +
                                          " pixels a side (" + s.context->renderer() + ")");
    const int samplesPerPixel = scene.image.samples * scene.image.samples;
    s.colorTarget = std::make_unique<RenderTarget>(gl, RenderTarget::Kind::Color, scene.image.width, scene.image.height, samplesPerPixel);
    if (s.colorTarget->samples() < samplesPerPixel)
        s.setup.notes.push_back("MSAA clamped to " + std::to_string(s.colorTarget->samples()) + " samples per pixel (GL_MAX_SAMPLES)");
    if (s.probeProgram)
        s.probeTarget = std::make_unique<RenderTarget>(gl, RenderTarget::Kind::Probe, scene.image.width, scene.image.height);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.Disable(GL_CULL_FACE);  // the seed draws both sides; back faces meet the silhouette test instead
    if (samplesPerPixel > 1) gl.Enable(GL_MULTISAMPLE);
    gl.check("glEnable(GL_DEPTH_TEST)");
    s.setup.uploadSeconds = secondsSince(start);
}

RasterRenderer::~RasterRenderer() {
    if (!impl_ || !impl_->context) return;
    Impl& s = *impl_;
    try {
        s.context->makeCurrent();
    } catch (const Error&) {
        return;  // the context goes with its objects
    }
    const GlFunctions& gl = s.gl();
    s.colorTarget.reset();
    s.probeTarget.reset();
    if (!s.colorVaos.empty()) gl.DeleteVertexArrays(GLsizei(s.colorVaos.size()), s.colorVaos.data());
    if (!s.probeVaos.empty()) gl.DeleteVertexArrays(GLsizei(s.probeVaos.size()), s.probeVaos.data());
    if (!s.texturedVaos.empty()) gl.DeleteVertexArrays(GLsizei(s.texturedVaos.size()), s.texturedVaos.data());
    for (GLuint b : s.sortedIndices)
        if (b) gl.DeleteBuffers(1, &b);
    for (const GpuMesh& m : s.meshes) {
        const GLuint buffers[] = {m.positions, m.normals, m.indices};
        gl.DeleteBuffers(3, buffers);
        if (m.texcoords) gl.DeleteBuffers(1, &m.texcoords);
    }
    s.textures.reset();
    s.texturedProgram.reset();
    s.colorProgram.reset();
    s.probeProgram.reset();
}

RasterFrame RasterRenderer::render() {
    Impl& s = *impl_;
    s.context->makeCurrent();
    RasterFrame frame;
    auto start = std::chrono::steady_clock::now();
    const bool alpha = s.scene.image.alpha;  // transparent background: premultiplied colour, alpha = coverage
    s.colorTarget->begin(alpha ? glm::vec3(0.0f) : s.scene.image.background, alpha ? 0.0f : 1.0f);
    const bool blended = hasTransparency(s.scene);
    s.drawObjects(*s.colorProgram, s.colorVaos, true, blended);
    if (blended) s.drawTransparent();
    s.gl().Finish();
    s.gl().check("glFinish");
    frame.drawSeconds = secondsSince(start);
    start = std::chrono::steady_clock::now();
    frame.image = s.colorTarget->readColor(alpha ? 4 : 3);
    frame.readSeconds = secondsSince(start);
    return frame;
}

RasterProbe RasterRenderer::renderProbe() {
    Impl& s = *impl_;
    if (!s.probeProgram) throw Error("raster: renderProbe needs RasterOptions::probe");
    s.context->makeCurrent();
    const auto start = std::chrono::steady_clock::now();
    s.probeTarget->begin(glm::vec3(0.0f));
    s.drawObjects(*s.probeProgram, s.probeVaos);
    std::vector<glm::vec4> values;
    std::vector<glm::uvec2> ids;
    s.probeTarget->readProbe(values, ids);

    RasterProbe probe = probeFromTarget(values, ids, s.scene.image.width, s.scene.image.height, [&](std::uint32_t object) {
        return object < s.meshOfObject.size() ? &s.meshes[s.meshOfObject[object]].meshTriangle : nullptr;
    });
    probe.seconds = secondsSince(start);
    return probe;
}

const RasterSetup& RasterRenderer::setup() const { return impl_->setup; }

std::string RasterRenderer::deviceDescription() const { return impl_->context->description(); }

}  // namespace celray::raster

namespace celray {

Image renderRaster(const Scene& scene, const RasterOptions& options) {
    validateScene(scene);
    raster::RasterRenderer renderer(scene, options);
    return toImage(renderer.render().image);
}

}  // namespace celray
