# The Embree back end: device and scene, rays, tiles, hit records, image output.
add_library(celray_tracer
    trace_scene.cpp
    ray_camera.cpp
    tile_kernel.cpp
    renderer.cpp
    image_io.cpp)
target_include_directories(celray_tracer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(celray_tracer
    PUBLIC celray_scene celray_toon glm::glm TBB::tbb
    PRIVATE celray_warnings embree celray_oiio)
