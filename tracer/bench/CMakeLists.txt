# celray bench: stage timings of a still against the Embree limit for the same rays, thread
# scaling, memory, a raster frame for comparison, CSV and a gnuplot plot.
add_library(celray_bench
    primary_traversal.cpp
    process_memory.cpp
    timing_summary.cpp
    bench_series.cpp
    raster_frame.cpp
    bench_case.cpp
    build_matrix.cpp
    bench_report.cpp)
target_include_directories(celray_bench PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(celray_bench
    PUBLIC celray_tracer celray_scene
    PRIVATE celray_warnings celray_raster embree TBB::tbb)
