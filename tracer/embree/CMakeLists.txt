# The Embree back end: device, scene and BVH, ray generation, the SIMD lane kernels that fill and
# shade Embree's ray packets, the tile scheduler, the bare-traversal reference the bench measures
# against. Embree appears in this folder only.
celray_library(celray_embree
    trace_scene.cpp
    geometry_plan.cpp
    render_memory.cpp
    hit_object.cpp
    ray_camera.cpp
    primary_rays.cpp
    packet_shading.cpp
    lane_kernels.cpp
    tile_kernel.cpp
    pixel_filter.cpp
    fill_lighting.cpp
    renderer.cpp
    aov_render.cpp
    primary_traversal.cpp
    view_check.cpp
    line_features.cpp
    line_row_surfaces.cpp
    line_coverage.cpp
    feature_lines.cpp
    texture_shading.cpp
    embree_version.cpp)
target_link_libraries(celray_embree
    PUBLIC celray_scene celray_image celray_shading glm::glm TBB::tbb
    PRIVATE embree)
# The lane kernels are compiled for several instruction sets (lane_kernels.hpp): no variant may
# fuse a multiply and an add, or it would round differently from the scalar shader; sqrt needs no
# errno so it vectorises; 64-byte vector arguments only ever meet always_inline helpers.
target_compile_options(celray_embree PRIVATE -ffp-contract=off -fno-math-errno -Wno-psabi)
