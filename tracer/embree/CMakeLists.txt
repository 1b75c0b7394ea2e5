# The Embree back end: device, scene and BVH, ray generation, the SIMD lane kernels that fill and
# shade Embree's ray packets, the tile scheduler, the bare-traversal reference the bench measures
# against. Embree appears in this folder only.
celray_library(celray_embree
    bvh/trace_scene.cpp
    bvh/trace_scene_update.cpp
    bvh/world_geometry.cpp
    bvh/geometry_plan.cpp
    bvh/render_memory.cpp
    bvh/hit_object.cpp
    bvh/mesh_adjacency.cpp
    kernel/ray_camera.cpp
    kernel/primary_rays.cpp
    kernel/packet_shading.cpp
    kernel/lane_kernels.cpp
    kernel/tile_kernel.cpp
    kernel/toon_looks.cpp
    kernel/pixel_filter.cpp
    kernel/fill_lighting.cpp
    kernel/ambient_occlusion.cpp
    kernel/shade_hits.cpp
    kernel/transparency.cpp
    kernel/secondary_rays.cpp
    renderer.cpp
    render_window.cpp
    passes/aov_render.cpp
    primary_traversal.cpp
    view_check.cpp
    lines/line_features.cpp
    lines/line_row_surfaces.cpp
    lines/line_coverage.cpp
    lines/contour_edges.cpp
    lines/short_strokes.cpp
    lines/line_strokes.cpp
    lines/feature_lines.cpp
    lines/reflected_lines.cpp
    lines/mesh_strokes.cpp
    lines/stroke_visibility.cpp
    lines/visible_strokes.cpp
    lines/svg_document.cpp
    kernel/texture_shading.cpp
    bvh/embree_version.cpp)
target_link_libraries(celray_embree
    PUBLIC celray_scene celray_image celray_shading glm::glm TBB::tbb
    PRIVATE embree)
# The lane kernels are compiled for several instruction sets (lane_kernels.hpp): no variant may
# fuse a multiply and an add, or it would round differently from the scalar shader; sqrt needs no
# errno so it vectorises; 64-byte vector arguments only ever meet always_inline helpers.
target_compile_options(celray_embree PRIVATE -ffp-contract=off -fno-math-errno -Wno-psabi)
