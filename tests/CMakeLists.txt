find_package(GTest REQUIRED)
include(GoogleTest)

# celray_test(NAME SOURCES... [LIBS ...]): one GoogleTest executable, each case its own CTest test.
# Tests that run the command line get CELRAY_EXE, and every test gets CELRAY_SOURCE_DIR.
function(celray_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main celray_warnings test_support ${ARG_LIBS})
  add_dependencies(${name} celray)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

add_library(test_support STATIC support/test_support.cpp)
target_include_directories(test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(test_support PUBLIC celray_embree celray_scene celray_internal GTest::gtest PRIVATE celray_warnings)
target_compile_definitions(test_support PRIVATE
    CELRAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CELRAY_EXE="$<TARGET_FILE:celray>")

celray_test(toon_shading_test SOURCES toon_shading_test.cpp LIBS celray_shading)
celray_test(analytic_images_test SOURCES analytic_images_test.cpp)
celray_test(mesh_loader_test SOURCES mesh_loader_test.cpp LIBS celray_mesh OpenMeshCore)
celray_test(scene_file_test SOURCES scene_file_test.cpp)
celray_test(library_api_test SOURCES library_api_test.cpp)
celray_test(image_io_test SOURCES image_io_test.cpp LIBS celray_image celray_oiio)
celray_test(raster_render_test SOURCES raster_render_test.cpp LIBS celray_raster)
celray_test(compare_analysis_test SOURCES compare_analysis_test.cpp LIBS celray_compare)
celray_test(compare_scenes_test SOURCES compare_scenes_test.cpp LIBS celray_compare)
celray_test(compare_cli_test SOURCES compare_cli_test.cpp LIBS celray_raster nlohmann_json::nlohmann_json)
celray_test(compare_report_html_test SOURCES compare_report_html_test.cpp)

# Robustness (bad input, faults, determinism). The helpers run the celray binary under limits,
# as an unprivileged user, or in the background to be interrupted.
add_library(robustness_support STATIC regression/process.cpp)
target_include_directories(robustness_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(robustness_support PRIVATE CELRAY_EXE="$<TARGET_FILE:celray>")
target_link_libraries(robustness_support PRIVATE celray_warnings celray_internal)
celray_test(validation_cli_test SOURCES validation_cli_test.cpp LIBS robustness_support)
if(CELRAY_SANITIZE)
  target_compile_definitions(validation_cli_test PRIVATE CELRAY_SANITIZED=1)
endif()
celray_test(atomic_output_test SOURCES atomic_output_test.cpp LIBS robustness_support)
celray_test(determinism_test SOURCES determinism_test.cpp LIBS robustness_support)
celray_test(regression_inputs_test SOURCES regression/regression_inputs_test.cpp)
# Debian's assimp-testmodels; the test fails (rather than skips) when the folder is missing.
find_path(CELRAY_ASSIMP_MODELS NAMES OBJ/box.obj PATHS /usr/share/assimp/models NO_DEFAULT_PATH
          DOC "models folder of Debian's assimp-testmodels package")
celray_test(corpus_assimp_test SOURCES corpus_assimp_test.cpp LIBS robustness_support)
target_compile_definitions(corpus_assimp_test PRIVATE CELRAY_ASSIMP_MODELS="${CELRAY_ASSIMP_MODELS}")

# Speed work (issue 4): the fast paths compute what the plain ones do, bit for bit, and
# `celray bench` runs end to end on a tiny series. Timings are measured by the bench, never
# asserted here.
celray_test(bench_packet_shading_test SOURCES bench_packet_shading_test.cpp)
target_compile_options(bench_packet_shading_test PRIVATE -ffp-contract=off)
celray_test(bench_setup_test SOURCES bench_setup_test.cpp)
celray_test(bench_command_test SOURCES bench_command_test.cpp LIBS celray_bench)
