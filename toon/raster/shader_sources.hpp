#pragma once
// Which GLSL the raster version runs. The built-in pair is the seed's phong.vert/phong.frag, byte
// for byte, whenever the scene's ToonPreset is the seed's; any other preset gets toon.frag,
// the same computation with the preset's numbers (and the point lighting mode) as uniforms. A user's
// own pair (--raster-shaders DIR) is taken as it is.
#include <string>
#include <vector>

#include <celray/toon_preset.hpp>

namespace celray::raster {

struct ShaderSource {
    std::string name;  // the file, or "built-in phong.frag", for messages
    std::string text;
};

struct ShaderPair {
    ShaderSource vertex;
    ShaderSource fragment;
};

// True when the preset's numbers and lighting mode are exactly the seed shader's literals.
bool isSeedShading(const ToonPreset& preset);

// beyondSeedLight: the scene has lights beyond the key, a key whose intensity or cone scales the
// band intensity (the seed's phong.frag draws its one light only) or a parallel camera (phong.frag's
// N.V is the perspective one).
ShaderPair builtinShaders(const ToonPreset& preset, bool beyondSeedLight = false);

// The fragment shader of textured draws (with textured.vert): toon.frag with TEXTURED defined
// (and GENERAL_MODEL when the general model is on).
ShaderSource texturedFragmentShader(const ToonPreset& preset);

// DIR/phong.vert and DIR/phong.frag. Throws Error("<file>: ...") when one cannot be read.
ShaderPair loadShaderFolder(const std::string& folder);

// The comparison's auxiliary fragment shader (intensity, N.V, object and triangle ids).
ShaderSource probeFragmentShader();

// Whether a vertex shader declares the seed's outputs fragPosition, fragNormal and lightVSPosition,
// which the probe reads. Checked in the text because a GL 3.3 driver links a fragment input that no
// vertex output writes (its value is then undefined) instead of refusing it.
bool declaresSeedOutputs(const ShaderSource& vertex);

// Writes the built-in phong.vert and phong.frag into an existing folder (atomically), so a user
// can start their own raster program from the seed's.
void writeSeedShaders(const std::string& folder);

// The files in `folder` that writeSeedShaders() would replace with other text (a phong.frag the
// user edited): `celray shaders` refuses to lose that work unless told --force. A file that
// exists but cannot be read counts as different.
std::vector<std::string> seedShadersThatDiffer(const std::string& folder);

}  // namespace celray::raster
