# The toon model: the scalar reference of the seed's fragment shader and its presets. No Embree, no GL.
celray_library(celray_shading toon_shading.cpp toon_preset.cpp toon_model.cpp toon_model_validation.cpp line_kinds.cpp fill_light.cpp key_light.cpp)
target_link_libraries(celray_shading PUBLIC celray_base glm::glm)
