# The scene both back ends consume: its file format (strict JSON), validation, camera, framing.
celray_library(celray_scene
    scene_file.cpp
    scene_meshes.cpp
    image_output.cpp
    image_output_keys.cpp
    gltf_scene.cpp
    gltf_placements.cpp
    scene_animation.cpp
    scene_json.cpp
    scene_lines.cpp
    scene_overrides.cpp
    scene_lights.cpp
    scene_toon.cpp
    scene_toon_model.cpp
    scene_blocks.cpp
    scene_names.cpp
    scene_aovs.cpp
    scene_validation.cpp
    light_validation.cpp
    camera.cpp
    turntable.cpp
    framing.cpp
    principal_axes.cpp)
target_link_libraries(celray_scene PUBLIC celray_mesh celray_shading PRIVATE celray_image nlohmann_json::nlohmann_json TBB::tbb)
