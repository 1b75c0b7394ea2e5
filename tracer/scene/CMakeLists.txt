# What both back ends share: the scene description, its file format, meshes and camera matrices.
add_library(celray_scene
    scene_file.cpp
    scene_validation.cpp
    camera.cpp
    mesh_loader.cpp
    mesh_file_check.cpp
    mesh_file_off.cpp
    mesh_file_ply.cpp
    mesh_file_obj.cpp
    input_file.cpp
    vertex_normals.cpp
    mesh_topology.cpp
    framing.cpp
    procedural_meshes.cpp)
target_include_directories(celray_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(celray_scene
    PUBLIC celray_toon glm::glm
    PRIVATE celray_warnings OpenMeshCore nlohmann_json::nlohmann_json TBB::tbb)
