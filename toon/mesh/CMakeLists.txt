# Triangle meshes as flat arrays: file readers (OpenMesh), structural prechecks, normals, topology
# summary, meshes generated in code, glTF files (tinygltf, compiled in gltf_model.cpp). OpenMesh appears in this folder only.
celray_library(celray_mesh
    mesh_loader.cpp
    fast_mesh_load.cpp
    fast_ply.cpp
    fast_stl.cpp
    mesh_finish.cpp
    mesh_file_check.cpp
    mesh_file_off.cpp
    mesh_file_ply.cpp
    ply_header.cpp
    obj_parse.cpp
    obj_corners.cpp
    obj_materials.cpp
    mtl_pieces.cpp
    obj_mesh_file.cpp
    vertex_normals.cpp
    mesh_topology.cpp
    vertex_weld.cpp
    mesh_weld.cpp
    smooth_normals.cpp
    smooth_fans.cpp
    smooth_fans_openmesh.cpp
    mesh_info.cpp
    gltf_model.cpp
    gltf_files.cpp
    gltf_accessors.cpp
    gltf_primitives.cpp
    gltf_materials.cpp
    gltf_content.cpp
    gltf_info.cpp
    procedural_meshes.cpp
    mesh_library_version.cpp)
target_link_libraries(celray_mesh PUBLIC celray_base glm::glm PRIVATE OpenMeshCore TBB::tbb tinyobjloader::tinyobjloader nlohmann_json::nlohmann_json)
# tinygltf forms the address of an image's bytes from the buffer view's offset before any check
# (&data[byteOffset]) and hands it to keepEncodedImage, which checks the view against its buffer
# and refuses it before a byte is read. The sanitizers' pointer-overflow check would stop at that
# address arithmetic for an offset near 2^64; every other check stays on for this file.
if(CELRAY_SANITIZE OR CELRAY_BUILD_FUZZERS)
  set_source_files_properties(gltf_model.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=pointer-overflow)
endif()
