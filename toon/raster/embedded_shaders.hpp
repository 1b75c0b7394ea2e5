#pragma once
// The shader files of toon/raster/shaders, compiled into the library (see embed_shaders.cmake).

namespace celray::raster::embedded {

extern const char phong_vert[];        // the seed's vertex shader, exactly
extern const char phong_frag[];        // the seed's fragment shader, exactly
extern const char toon_preset_frag[];  // phong.frag with the ToonPreset's numbers as uniforms, and point lighting
extern const char probe_frag[];        // the comparison's auxiliary pass
extern const char textured_vert[];      // phong.vert passing the texture coordinates on
extern const char textured_frag[];      // toon_preset.frag with diffuseColor * texture
extern const char toon_model_frag[];    // the general toon model (ToonPreset::model)
extern const char key_light_glsl[];     // the key light's intensity and cone, #included by the shaders above
extern const char fill_lights_glsl[];   // the fill lights' uniforms and weight, #included likewise

}  // namespace celray::raster::embedded
