# celray bench: stage timings, the Embree limit, scaling, memory, CSV and plot.
add_library(celray_bench
    primary_traversal.cpp)
target_include_directories(celray_bench PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(celray_bench
    PUBLIC celray_tracer celray_scene
    PRIVATE celray_warnings embree TBB::tbb)
