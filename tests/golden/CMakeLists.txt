# Golden images: every bundled scene, traced and rastered, and the README's pictures against the
# reference PNGs under scenes/images (tests/golden/README.md; tests/golden/regenerate.sh makes them).
#
# The scenes are globbed with CONFIGURE_DEPENDS and compiled into the test, so adding a scene re-runs
# CMake, rebuilds the test and CTest lists the new scene's cases.
file(GLOB golden_scene_files CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/scenes/*.json")
set(golden_scenes "")
foreach(file IN LISTS golden_scene_files)
  get_filename_component(name "${file}" NAME_WE)
  list(APPEND golden_scenes "${name}")
endforeach()
list(JOIN golden_scenes "," golden_scene_list)

celray_test(golden_images_test SOURCES golden_images_test.cpp golden_compare.cpp
    LIBS celray_image celray_raster celray_compare)
target_compile_definitions(golden_images_test PRIVATE
    GOLDEN_SCENES="${golden_scene_list}"
    # where a failing comparison leaves the render for a look (the build folder persists)
    GOLDEN_ACTUAL_DIR="${CMAKE_CURRENT_BINARY_DIR}/actual"
    GOLDEN_BUILD_DIR="${PROJECT_BINARY_DIR}")
