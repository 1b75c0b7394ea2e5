celray_test(raster_command_test SOURCES raster_command_test.cpp LIBS celray_raster celray_oiio)
celray_test(compare_command_test SOURCES compare_command_test.cpp LIBS celray_raster nlohmann_json::nlohmann_json)
celray_test(bench_command_test SOURCES bench_command_test.cpp LIBS celray_bench)
# Bare mesh files: their background, the camera options on any scene, the warnings from what the camera sees.
celray_test(bare_mesh_test SOURCES bare_mesh_test.cpp LIBS celray_cli)
celray_test(usage_errors_test SOURCES usage_errors_test.cpp)
# celray info: mesh topology counts as text and JSON, and its errors.
celray_test(info_command_test SOURCES info_command_test.cpp LIBS nlohmann_json::nlohmann_json)
celray_test(lines_options_test SOURCES lines_options_test.cpp LIBS celray_image celray_oiio)
# --threads N under a one-CPU affinity mask: N workers ran, the same image.
celray_test(thread_count_test SOURCES thread_count_test.cpp)
# Cameras that once aborted in Embree, through render and compare (issue 15).
celray_test(extreme_camera_commands_test SOURCES extreme_camera_commands_test.cpp)
# Start-up without OpenImageIO: --version and PNG renders never load it, other formats load the image
# module on demand, a missing module is one line.
celray_test(startup_test SOURCES startup_test.cpp LIBS celray_image)
# --weld and --smooth-angle: the flat cube in both back ends, the scene keys, info, bad angles.
celray_test(weld_options_test SOURCES weld_options_test.cpp LIBS celray_image celray_oiio nlohmann_json::nlohmann_json)
# glTF files as bare scenes: the same image as the scene written as JSON, info, --camera.
celray_test(gltf_scene_test SOURCES gltf_scene_test.cpp LIBS celray_image celray_oiio)
# --alpha, --color-space, --filter and their scene keys, in render and raster; their errors.
celray_test(output_options_test SOURCES output_options_test.cpp LIBS celray_image)
celray_test(preset_option_test SOURCES preset_option_test.cpp LIBS celray_image celray_oiio)
# Values that slipped through or got a wrong message: non-finite numbers on every float option, an
# empty aovs list, -o and --aov as one file through a linked folder, depthThreshold, compare with alpha.
celray_test(hostile_values_test SOURCES hostile_values_test.cpp)
# --svg FILE: the strokes beside the image, the same for any thread count, bad file names refused first.
celray_test(svg_option_test SOURCES svg_option_test.cpp)
# Sequences: --frame, --frames, output patterns, --turntable and camera.turntable, --skip-existing;
# each frame of a sequence byte for byte the frame rendered alone (render and raster).
celray_test(frames_test SOURCES frames_test.cpp)
# glTF animation in sequences: a moving object, camera and light; each frame the frame alone (render
# and raster); the BVH refit, not rebuilt; --animation, --fps, `celray info`'s animations.
celray_test(gltf_animation_frames_test SOURCES gltf_animation_frames_test.cpp LIBS celray_image celray_oiio)
# Slurm.FrameArray: a one-node Slurm started on localhost in a temporary folder runs an 8-frame
# turntable through examples/slurm (a job array and its dependent finish step), each frame byte for
# byte the frame rendered alone, and a rerun renders only the missing frames.
add_test(NAME Slurm.FrameArray COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:celray> ${PROJECT_SOURCE_DIR})
set_tests_properties(Slurm.FrameArray PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
# Slurm.TileMerge: the same one-node Slurm runs a 16-tile still through examples/slurm/submit_tiles.sh
# (an array of render --tile I/16, a dependent merge), byte for byte the frame rendered alone.
add_test(NAME Slurm.TileMerge COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:celray> ${PROJECT_SOURCE_DIR} tiles)
set_tests_properties(Slurm.TileMerge PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
# Tiles.MergeEqualsUntiled: render --tile I/N (N = 1, 2, 3, 4, 7, 16) and --crop, joined by merge,
# byte for byte the untiled PNG, EXR and passes on a scene with wide tapered lines, 3x3 samples and
# a wide filter; merge refuses gaps, overlaps and mismatched tiles; bad --tile/--crop values.
add_test(NAME Tiles.MergeEqualsUntiled COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tiles_test.sh $<TARGET_FILE:celray> ${PROJECT_SOURCE_DIR})
set_tests_properties(Tiles.MergeEqualsUntiled PROPERTIES TIMEOUT 900)
