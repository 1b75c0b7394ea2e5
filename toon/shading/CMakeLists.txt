# The toon model: the scalar reference of the seed's fragment shader and its presets. No Embree, no GL.
celray_library(celray_shading field_check.cpp parameters.cpp toon_shading.cpp toon_preset.cpp toon_model.cpp toon_model_validation.cpp line_kinds.cpp fill_light.cpp key_light.cpp light_view.cpp ambient_occlusion.cpp)
target_link_libraries(celray_shading PUBLIC celray_base glm::glm)
# The scalar reference computes shaded values: it rounds as the tracer's lane kernels do (no fused
# multiply-add, tracer/embree/CMakeLists.txt), whatever the compiler's default.
target_compile_options(celray_shading PRIVATE -ffp-contract=off -fno-math-errno)
