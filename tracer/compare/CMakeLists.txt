# Raster version vs tracer, every differing pixel explained, and the report.
celray_library(celray_compare
    compare.cpp
    compare_output.cpp
    compare_report.cpp
    pixel_analysis.cpp
    pixel_class.cpp
    diff_images.cpp
    label_font.cpp
    pixel_crops.cpp
    base64.cpp
    line_widths.cpp
    line_width_plot.cpp)
target_link_libraries(celray_compare
    PUBLIC celray_raster celray_embree celray_scene celray_shading
    PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
