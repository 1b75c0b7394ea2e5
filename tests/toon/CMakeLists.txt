celray_test(toon_shading_test SOURCES toon_shading_test.cpp LIBS celray_shading)
celray_test(mesh_loader_test SOURCES mesh_loader_test.cpp LIBS celray_mesh OpenMeshCore)
# The fast binary PLY and STL path, bit for bit against the OpenMesh readers.
celray_test(fast_binary_mesh_test SOURCES fast_binary_mesh_test.cpp LIBS celray_mesh TBB::tbb)
# ASCII PLY texture coordinates (u v, s t, texture_u texture_v) from the structure walk.
celray_test(ply_texcoords_test SOURCES ply_texcoords_test.cpp LIBS celray_mesh)
celray_test(vertex_normals_test SOURCES vertex_normals_test.cpp LIBS celray_mesh TBB::tbb)
# The parallel counting sort behind the edge map and the normals, and binary PLY loads, in arenas of 1, 2 and 7 workers.
celray_test(triangle_buckets_test SOURCES triangle_buckets_test.cpp LIBS celray_mesh TBB::tbb)
# A load that hands over its geometry before the normals and topology summary: the same mesh, stats and warnings once completed.
celray_test(deferred_analysis_test SOURCES deferred_analysis_test.cpp LIBS celray_mesh celray_scene)
celray_test(scene_file_test SOURCES scene_file_test.cpp LIBS celray_scene)
celray_test(scene_lights_test SOURCES scene_lights_test.cpp LIBS celray_scene)
celray_test(scene_blocks_test SOURCES scene_blocks_test.cpp LIBS celray_scene)
celray_test(image_file_test SOURCES image_file_test.cpp LIBS celray_image celray_oiio)
# PNG through libspng: the pixels OpenImageIO's writer stored, the vectorised 8-bit conversion, no module loaded.
celray_test(png_writer_test SOURCES png_writer_test.cpp LIBS celray_image celray_oiio)
# Reading images that lie: FIFOs and devices refused, claimed sizes checked, memory that of the real rows.
celray_test(image_read_limits_test SOURCES image_read_limits_test.cpp LIBS celray_image)
# Cryptomatte: MurmurHash3, the id conversion and the ranking against the specification's numbers,
# and the coverage of wide filters against their weights summed in two dimensions.
# celray's own EXR writer of the passes: read back by OpenImageIO bit for bit, half as Imath rounds,
# the same bytes for 1/2/7 threads, bad channel lists refused.
find_package(ZLIB REQUIRED)  # the writer test checks its zlib stream against zlib's own
celray_test(exr_channel_writer_test SOURCES exr_channel_writer_test.cpp LIBS celray_image celray_oiio TBB::tbb ZLIB::ZLIB)
# The row conversion to half (F16C where the CPU has it) gives halfBits' bits, FTZ/DAZ off and on.
celray_test(half_rows_test SOURCES half_rows_test.cpp LIBS celray_image)
celray_test(cryptomatte_test SOURCES cryptomatte_test.cpp LIBS celray_image celray_scene)
celray_test(raster_render_test SOURCES raster_render_test.cpp LIBS celray_raster)
celray_test(toon_fields_test SOURCES toon_fields_test.cpp LIBS celray_shading celray_scene)
celray_test(framing_test SOURCES framing_test.cpp LIBS celray_scene celray_mesh)
celray_test(mesh_info_test SOURCES mesh_info_test.cpp LIBS celray_mesh OpenMeshCore TBB::tbb)
celray_test(scene_lines_test SOURCES scene_lines_test.cpp LIBS celray_scene)
# The scale-aware mesh and scene checks, and the model-matrix rule (issue 15).
celray_test(scene_checks_test SOURCES scene_checks_test.cpp LIBS celray_scene celray_mesh)
celray_test(material_slots_test SOURCES material_slots_test.cpp LIBS celray_mesh celray_scene)
celray_test(obj_reader_test SOURCES obj_reader_test.cpp LIBS celray_mesh TBB::tbb)
# --weld and --smooth-angle: welding, Blender's auto smooth on OpenMesh's topology, the scene keys.
find_path(CELRAY_ASSIMP_MODELS_SMOOTH NAMES PLY/Wuson.ply PATHS /usr/share/assimp/models NO_DEFAULT_PATH
          DOC "models folder of Debian's assimp-testmodels package")
celray_test(smooth_normals_test SOURCES smooth_normals_test.cpp LIBS celray_mesh celray_scene TBB::tbb)
target_compile_definitions(smooth_normals_test PRIVATE CELRAY_ASSIMP_MODELS="${CELRAY_ASSIMP_MODELS_SMOOTH}")
# The parallel smooth fans against OpenMesh's, bit for bit; both welds on any thread count.
celray_test(smooth_fans_test SOURCES smooth_fans_test.cpp LIBS celray_mesh TBB::tbb)
celray_test(smooth_reference_test SOURCES smooth_reference_test.cpp LIBS celray_mesh TBB::tbb)
celray_test(triangle_adjacency_test SOURCES triangle_adjacency_test.cpp LIBS celray_mesh TBB::tbb)
celray_test(joined_edges_test SOURCES joined_edges_test.cpp LIBS celray_mesh TBB::tbb)
celray_test(texture_sampler_test SOURCES texture_sampler_test.cpp LIBS celray_image)
# The tracer's MIP pyramid: levels, analytic box and trilinear values, anisotropic, wrap modes, threads.
celray_test(texture_pyramid_test SOURCES texture_pyramid_test.cpp LIBS celray_image TBB::tbb)
celray_test(scene_texture_keys_test SOURCES scene_texture_keys_test.cpp LIBS celray_scene)
celray_test(gltf_test SOURCES gltf_test.cpp LIBS celray_scene celray_mesh)
# glTF animation: each interpolation's value at given times (worked by hand from the spec), the
# hierarchy, the camera and lights following their nodes, names, broken channels refused.
celray_test(gltf_animation_test SOURCES gltf_animation_test.cpp LIBS celray_scene celray_mesh)
# Alpha and colour space of written images: the sRGB curve, straight PNG and premultiplied EXR alpha,
# the EXR's linear values and tag (image.alpha, image.colorSpace).
celray_test(image_encoding_test SOURCES image_encoding_test.cpp LIBS celray_image celray_oiio)
celray_test(image8_encoding_test SOURCES image8_encoding_test.cpp LIBS celray_image TBB::tbb)
celray_test(toon_model_test SOURCES toon_model_test.cpp LIBS celray_scene celray_image celray_oiio)
# MTL libraries: many materials de-duplicated in linear time, a library named twice, a byte-order mark.
celray_test(obj_materials_test SOURCES obj_materials_test.cpp LIBS celray_mesh tinyobjloader::tinyobjloader)
# Recomputed normals of an OBJ split only by normal or texture indices: shared per position, as OpenMesh and Blender compute them.
celray_test(obj_split_normals_test SOURCES obj_split_normals_test.cpp LIBS celray_mesh)
# Styles per object and per material in the scene file: the merge order and the errors (issue 23 item 4).
celray_test(scene_overrides_test SOURCES scene_overrides_test.cpp LIBS celray_scene)
