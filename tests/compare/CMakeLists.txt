celray_test(pixel_analysis_test SOURCES pixel_analysis_test.cpp LIBS celray_compare)
celray_test(pixel_depth_analysis_test SOURCES pixel_depth_analysis_test.cpp LIBS celray_compare)
celray_test(report_parts_test SOURCES report_parts_test.cpp LIBS celray_compare nlohmann_json::nlohmann_json)
celray_test(compare_scenes_test SOURCES compare_scenes_test.cpp LIBS celray_compare nlohmann_json::nlohmann_json)
celray_test(report_html_test SOURCES report_html_test.cpp LIBS nlohmann_json::nlohmann_json)
celray_test(line_widths_test SOURCES line_widths_test.cpp LIBS celray_compare)
celray_test(line_width_targets_test SOURCES line_width_targets_test.cpp LIBS celray_compare celray_raster)
celray_test(material_slots_compare_test SOURCES material_slots_compare_test.cpp LIBS celray_compare celray_raster)
celray_test(obj_file_compare_test SOURCES obj_file_compare_test.cpp LIBS celray_compare celray_raster celray_scene)
celray_test(textured_box_test SOURCES textured_box_test.cpp LIBS celray_compare celray_raster)
# Every toon preset (the general model's toon.frag variant included) on every bundled scene.
celray_test(presets_compare_test SOURCES presets_compare_test.cpp LIBS celray_compare)
# The key light's intensity and spot cone on both back ends (issue 12).
celray_test(key_light_test SOURCES key_light_test.cpp LIBS celray_compare celray_raster celray_scene)
# Issue 23 item 5: the N.V line and the rim bounded to curved shading; cel's three bands.
celray_test(flat_faces_test SOURCES flat_faces_test.cpp LIBS celray_compare)
# Orthographic cameras: raster and trace agree, parallel rays, the scene file's type and size.
celray_test(orthographic_camera_test SOURCES orthographic_camera_test.cpp LIBS celray_compare celray_raster celray_scene)
# Toon models per object and per material on the raster back end agree with the tracer (issue 23 item 4).
celray_test(style_overrides_compare_test SOURCES style_overrides_compare_test.cpp LIBS celray_compare celray_raster)
# The material's opacity on the raster back end: panes' composite, the order, raster vs trace.
celray_test(transparency_compare_test SOURCES transparency_compare_test.cpp LIBS celray_compare celray_raster celray_scene)
