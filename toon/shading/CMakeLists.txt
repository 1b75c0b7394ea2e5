# The shading model: pure functions of a hit record. No Embree, no GL.
add_library(celray_toon toon_shading.cpp toon_preset.cpp)
target_include_directories(celray_toon PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(celray_toon PUBLIC glm::glm PRIVATE celray_warnings)
