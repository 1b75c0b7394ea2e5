# Triangle meshes as flat arrays: file readers (OpenMesh), structural prechecks, normals, topology
# summary, meshes generated in code, glTF files (tinygltf, compiled in gltf/gltf_model.cpp). OpenMesh appears in this folder only.
celray_library(celray_mesh
    openmesh/mesh_loader.cpp
    binary/fast_mesh_load.cpp
    binary/fast_ply.cpp
    binary/fast_stl.cpp
    repair/mesh_finish.cpp
    openmesh/mesh_file_check.cpp
    openmesh/mesh_file_off.cpp
    openmesh/mesh_file_ply.cpp
    openmesh/ply_header.cpp
    obj/obj_parse.cpp
    obj/obj_corners.cpp
    obj/obj_materials.cpp
    obj/mtl_pieces.cpp
    obj/obj_mesh_file.cpp
    repair/vertex_normals.cpp
    repair/normal_smoothing.cpp
    repair/mesh_topology.cpp
    repair/vertex_weld.cpp
    repair/mesh_weld.cpp
    repair/smooth_normals.cpp
    repair/smooth_fans.cpp
    repair/smooth_ring.cpp
    repair/smooth_distinct.cpp
    repair/smooth_fans_openmesh.cpp
    repair/triangle_adjacency.cpp
    repair/joined_edges.cpp
    mesh_info.cpp
    gltf/gltf_model.cpp
    gltf/gltf_files.cpp
    gltf/gltf_accessors.cpp
    gltf/gltf_primitives.cpp
    gltf/gltf_materials.cpp
    gltf/gltf_content.cpp
    gltf/gltf_animation.cpp
    gltf/gltf_info.cpp
    procedural_meshes.cpp
    openmesh/mesh_library_version.cpp)
target_link_libraries(celray_mesh PUBLIC celray_base glm::glm PRIVATE OpenMeshCore TBB::tbb tinyobjloader::tinyobjloader nlohmann_json::nlohmann_json)
# tinygltf forms the address of an image's bytes from the buffer view's offset before any check
# (&data[byteOffset]) and hands it to keepEncodedImage, which checks the view against its buffer
# and refuses it before a byte is read. The sanitizers' pointer-overflow check would stop at that
# address arithmetic for an offset near 2^64; every other check stays on for this file.
if(CELRAY_SANITIZE OR CELRAY_BUILD_FUZZERS)
  set_source_files_properties(gltf/gltf_model.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=pointer-overflow)
endif()
