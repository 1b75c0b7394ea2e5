# celray bench: stage timings of a still against the Embree limit for the same rays, thread
# scaling, memory, a raster frame for comparison, CSV and a gnuplot plot.
celray_library(celray_bench
    process_memory.cpp
    timing_summary.cpp
    bench_series.cpp
    raster_frame.cpp
    bench_case.cpp
    passes_frame.cpp
    build_matrix.cpp
    bench_report.cpp
    startup_bench.cpp)
target_link_libraries(celray_bench PUBLIC celray_embree celray_scene PRIVATE celray_raster TBB::tbb)
