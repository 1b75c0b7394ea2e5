#pragma once
// A traced render with its passes (AOVs): the colour image, and the same frame's passes as named
// float channels for one multi-layer OpenEXR file (celray render --aov FILE.exr):
//
//     R G B A        the colour image as the render writes it; A = coverage (the share of samples
//                    that hit; with a wider filter than the pixel box, the colour image's filtered alpha)
//     Z              view depth of the pixel-centre sample (-z in camera space); +inf: background
//     N.X N.Y N.Z    its unit view-space shading normal
//     intensity band shadow    its toon intensity after the shadow test, band (0 low, 1 mid,
//                    2 highlight), and 1 where a shadow ray found the light blocked
//     line           feature-line strength; line.<kind> (line.outline ...) per kind the scene draws
//     objectId materialId      index of the object / material name (-1: background)
//     CryptoObject00.RGBA, CryptoMaterial00.RGBA, and 01, 02 where some pixel ranks three or five
//                    names: Cryptomatte (toon/image/cryptomatte.hpp)
//
// In the file (passes.formats): A, N, intensity, band, line and shadow are half (their values
// fit 11 significant bits: unit vectors, [0, 1] fractions, small integers); the colour, Z, the ids
// and Cryptomatte 32-bit float (tracer/cli/README.md, "Render passes", says why).
// "The pixel-centre sample" is sample (s/2, s/2) of --samples s, the one the comparison records
// keep; every pass is taken from the very values the colour image was shaded from. The Cryptomatte
// coverage weighs every sample as the colour image's reconstruction filter does (image.filter: the
// pixel's own samples for the box, the whole footprint for a wider filter), so a one-object matte
// is the image's alpha. Scene::image.aovs picks the passes (empty: all).
// The render without passes (celray::render) does none of this work.
#include <memory>
#include <string>

#include <celray/channel_image.hpp>
#include <celray/image.hpp>
#include <celray/scene.hpp>
#include <celray/trace.hpp>

namespace celray {

struct AovRender {
    Image color;          // what render() returns for the same scene
    ChannelImage passes;  // R G B A and the passes, in the order above
};

// Throws as render() does.
AovRender renderWithAovs(const Scene& scene, const TraceScene& traced, const RenderOptions& options = {},
                         RenderStats* stats = nullptr);

// How renderAovFrame keeps the records of the passes the file holds as half (N, intensity): Exact
// as the floats the image was shaded from (takePasses() gives renderWithAovs' values), or AsFile,
// as the file's halves, for passes that only go to files (celray render --aov): half the memory,
// the same bytes from writePasses() and from writeChannelImage(takePasses()), but takePasses()
// then holds those channels rounded to half.
enum class AovRecords { Exact, AsFile };

// The same render with its passes kept as the tile kernel recorded them: a pass that is not one
// of those records (the colour, A, band, shadow, line.<kind>, the ids) is made a block of rows at
// a time as writePasses() writes it, instead of as a plane of its own, and so are the
// Cryptomatte layers past rank 0 (celray render --aov at 1080p: 159 MB peak instead of 243 MB).
// writePasses(path) writes the bytes writeChannelImage(takePasses(), path) would.
class AovFrame {
public:
    AovFrame();
    AovFrame(AovFrame&&) noexcept;
    AovFrame& operator=(AovFrame&&) noexcept;
    ~AovFrame();

    const Image& color() const;  // what render() returns for the same scene
    // The passes' .exr, as writeChannelImage writes it (throws as it does; nothing is left at
    // `path` on failure). May be called more than once, before takePasses() and takeColor().
    void writePasses(const std::string& path) const;
    // AovRender::passes, made whole. The frame's passes are moved out: call once, before takeColor().
    ChannelImage takePasses();
    Image takeColor();  // the colour image moved out (the frame is spent)

private:
    friend AovFrame renderAovFrame(const Scene&, const TraceScene&, const RenderOptions&, RenderStats*, AovRecords);
    struct State;
    std::unique_ptr<State> state_;
};

// Throws as render() does.
AovFrame renderAovFrame(const Scene& scene, const TraceScene& traced, const RenderOptions& options = {},
                        RenderStats* stats = nullptr, AovRecords records = AovRecords::Exact);

}  // namespace celray
