# The celray command line. Subcommands are a library so tests and tools can link them. The
# program links the static layers directly (no shared library to load at start-up).
celray_library(celray_cli command_support.cpp interrupt.cpp terminal_progress.cpp scene_arguments.cpp output_arguments.cpp camera_arguments.cpp view_warnings.cpp render_command.cpp overlapped_build.cpp frame_sequence.cpp frame_loop.cpp tile_arguments.cpp render_identity.cpp render_tile_output.cpp merge_command.cpp
    raster_command.cpp compare_command.cpp bench_command.cpp info_command.cpp usage_error.cpp suggestion.cpp version_text.cpp)
target_link_libraries(celray_cli PUBLIC celray_embree celray_scene celray_raster celray_compare celray_bench CLI11::CLI11
    PRIVATE nlohmann_json::nlohmann_json)

add_executable(celray main.cpp)
target_link_libraries(celray PRIVATE celray_cli celray_warnings celray_internal)
