# Small programs that use the library as a user would.
add_executable(make_meshes make_meshes.cpp)
target_link_libraries(make_meshes PRIVATE celray_scene celray_warnings)

add_executable(trace_beside_raster trace_beside_raster.cpp)
target_link_libraries(trace_beside_raster PRIVATE celray_tracer celray_warnings)
