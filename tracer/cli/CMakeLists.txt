# The celray command line. Subcommands are a library so tests and tools can link them.
add_library(celray_cli command_support.cpp scene_arguments.cpp render_command.cpp
    raster_command.cpp compare_command.cpp bench_command.cpp)
target_include_directories(celray_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(celray_cli PUBLIC celray_tracer celray_scene celray_raster celray_compare celray_bench CLI11::CLI11 PRIVATE celray_warnings)

add_executable(celray main.cpp)
target_link_libraries(celray PRIVATE celray_cli celray_warnings)
