# The Embree back end: device and scene, rays, tiles, hit records, image output.
add_library(celray_tracer
    trace_scene.cpp
    ray_camera.cpp
    primary_rays.cpp
    packet_shading.cpp
    lane_kernels.cpp
    tile_kernel.cpp
    renderer.cpp
    image_io.cpp)
target_include_directories(celray_tracer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(celray_tracer
    PUBLIC celray_scene celray_toon glm::glm TBB::tbb
    PRIVATE celray_warnings embree celray_oiio)
# The lane kernels are compiled for several instruction sets (lane_kernels.hpp): no variant may
# fuse a multiply and an add, or it would round differently from the scalar shader; sqrt needs no
# errno so it vectorises; 64-byte vector arguments only ever meet always_inline helpers.
target_compile_options(celray_tracer PRIVATE -ffp-contract=off -fno-math-errno -Wno-psabi)
