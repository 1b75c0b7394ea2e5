# celray's comparison mode: raster version vs tracer, every differing pixel explained. A library,
# so a program embedding celray can call it without the command line.
add_library(celray_compare
    compare.cpp
    compare_output.cpp
    compare_report.cpp
    pixel_analysis.cpp
    pixel_class.cpp
    diff_images.cpp
    base64.cpp)
target_include_directories(celray_compare PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(celray_compare
    PUBLIC celray_raster celray_tracer celray_scene celray_toon
    PRIVATE celray_warnings nlohmann_json::nlohmann_json Threads::Threads)
