#pragma once
// The shader files of toon/raster/shaders, compiled into the library (see embed_shaders.cmake).

namespace celray::raster::embedded {

extern const char phong_vert[];        // the seed's vertex shader, exactly
extern const char phong_frag[];        // the seed's fragment shader, exactly
extern const char toon_frag[];         // every other built-in fragment shader, one variant per #define
extern const char textured_vert[];     // phong.vert passing the texture coordinates on
extern const char key_light_glsl[];    // the key light's intensity and cone, #included by toon.frag
extern const char fill_lights_glsl[];  // the fill lights' uniforms and weight, #included likewise

}  // namespace celray::raster::embedded
