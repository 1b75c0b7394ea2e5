celray_test(analytic_images_test SOURCES analytic_images_test.cpp)
celray_test(public_api_test SOURCES public_api_test.cpp LIBS celray_compare celray_raster)
# The lane kernels compute what the scalar shader does, bit for bit: compiled as the kernels are.
celray_test(packet_shading_matches_scalar_test SOURCES packet_shading_matches_scalar_test.cpp)
target_compile_options(packet_shading_matches_scalar_test PRIVATE -ffp-contract=off)
# A whole sample with fill lights, a spot key and a texture colour: lanes against shadePixel.
celray_test(pixel_shading_matches_scalar_test SOURCES pixel_shading_matches_scalar_test.cpp)
target_compile_options(pixel_shading_matches_scalar_test PRIVATE -ffp-contract=off)
celray_test(packet_shading_analytic_test SOURCES packet_shading_analytic_test.cpp)
celray_test(determinism_test SOURCES determinism_test.cpp)
celray_test(feature_lines_test SOURCES feature_lines_test.cpp)
# Creases that follow the shading, short strokes dropped, a scan's normals smoothed (issue 23).
celray_test(line_cleanup_test SOURCES line_cleanup_test.cpp)
# Cameras that once aborted in Embree, and the documented coordinate and camera limits (issue 15).
celray_test(extreme_cameras_test SOURCES extreme_cameras_test.cpp)
celray_test(instancing_test SOURCES instancing_test.cpp)
celray_test(line_topology_memory_test SOURCES line_topology_memory_test.cpp LIBS celray_mesh)
# Coverage alpha and the reconstruction filters (image.alpha, image.filter).
celray_test(output_filters_test SOURCES output_filters_test.cpp)
# Lights beyond the key light: analytic steps, cones, shadows, thread-count identity (issue 12).
celray_test(fill_lights_test SOURCES fill_lights_test.cpp)
celray_test(fill_light_lanes_test SOURCES fill_light_lanes_test.cpp)
target_compile_options(fill_light_lanes_test PRIVATE -ffp-contract=off)
# The general toon model on an analytic sphere, and its thread-count determinism.
celray_test(toon_model_images_test SOURCES toon_model_images_test.cpp)
# Stepped ambient occlusion (toon.ao): only the steps appear, the rest unchanged, any thread count.
celray_test(ambient_occlusion_test SOURCES ambient_occlusion_test.cpp)
# Mirrors and glass (issue 26): Snell's law, bit-identical when off, the bounce budget, threads.
celray_test(mirror_glass_test SOURCES mirror_glass_test.cpp)
celray_test(mirror_looks_test SOURCES mirror_looks_test.cpp)
celray_test(reflected_lines_test SOURCES reflected_lines_test.cpp)
# The render passes (--aov): channels, agreement with the colour image, ids, Cryptomatte.
celray_test(aov_passes_test SOURCES aov_passes_test.cpp)
celray_test(aov_cryptomatte_test SOURCES aov_cryptomatte_test.cpp)
# The feature-line pass's quick test never rules out a line its exact test finds.
celray_test(line_row_surfaces_test SOURCES line_row_surfaces_test.cpp)
# The line pass reaches one welded adjacency per traced mesh, made only where a style needs it.
celray_test(line_adjacency_test SOURCES line_adjacency_test.cpp)
# The contour kind: the outline on a sphere, folds inside a torus and a sine sheet, any thread count, the cel preset.
celray_test(contour_lines_test SOURCES contour_lines_test.cpp)
# Issue 23 item 4: the width by depth, the taper and the chain step they read (line_strokes.hpp).
celray_test(line_styling_test SOURCES line_styling_test.cpp)
celray_test(host_settings_validation_test SOURCES host_settings_validation_test.cpp LIBS celray_compare celray_raster)
# The SVG strokes (--svg): exact cube edges, a sphere's contour, occlusion, the raster lines, threads.
celray_test(svg_strokes_test SOURCES svg_strokes_test.cpp)
# A kept TraceScene updated for moved objects renders as a fresh build, bit for bit.
celray_test(trace_scene_update_test SOURCES trace_scene_update_test.cpp)
# Styles per object and per material: widths, colours, kinds, on/off, toon models of their own (issue 23 item 4).
celray_test(style_overrides_test SOURCES style_overrides_test.cpp)
# The material's opacity: stacked panes' analytic composite, the blend order, shadows through panes, threads.
celray_test(transparency_test SOURCES transparency_test.cpp)
# A glTF animation's frames refit one kept TraceScene and render as a fresh build, bit for bit.
celray_test(gltf_animation_refit_test SOURCES gltf_animation_refit_test.cpp)
# Issue 27 item 2: the contour edges kept for the grid answer every grid segment as all of them do.
celray_test(contour_edges_test SOURCES contour_edges_test.cpp)
