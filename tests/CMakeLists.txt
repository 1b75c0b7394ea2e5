# The test suite, one folder per unit:
#   layers/      the include check (the layers point one way)
#   docs/        the documentation: README.md stays short, its one-minute commands run, every link resolves
#   toon/        the toon layer: shading, meshes, scene files, image files, the raster back end
#   tracer/      the Embree back end: analytic images, the lane kernels against the scalar shader,
#                determinism, the public API
#   compare/     raster-vs-trace analysis, the bundled scenes' agreement, the HTML report
#   cli/         the celray command line, subcommand by subcommand
#   robustness/  bad input, interrupted and failed writes, replayed fuzz findings, a real-world corpus
#   golden/      every bundled scene and README picture against its reference image
#   package/     install, then build and run an example against the installed package
#   python/      the Python module (unittest): the README example, arrays vs files, errors, threads
#   blender/     the Blender add-on headless: renders through the CELRAY engine (with the Python module)
#   support/     what the tests share (temporary folders, scenes in code, the process runner)
#   fuzz/        libFuzzer targets (built separately, tests/run_extra_checks.sh runs them)
find_package(GTest REQUIRED)
include(GoogleTest)

# celray_test(NAME SOURCES... [LIBS ...]): one GoogleTest executable, each case its own CTest test.
# Every test gets CELRAY_SOURCE_DIR and can run the command line (CELRAY_EXE, tests/support/process.hpp).
function(celray_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main celray_warnings celray_internal test_support ${ARG_LIBS})
  add_dependencies(${name} celray)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

add_library(test_support STATIC support/test_support.cpp support/process.cpp support/gltf_builder.cpp support/pane_scenes.cpp)
target_link_libraries(test_support PUBLIC celray_embree celray_scene celray_internal GTest::gtest nlohmann_json::nlohmann_json PRIVATE celray_warnings)
target_compile_definitions(test_support PRIVATE
    CELRAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CELRAY_EXE="$<TARGET_FILE:celray>")

add_subdirectory(layers)
add_subdirectory(docs)
add_subdirectory(toon)
add_subdirectory(tracer)
add_subdirectory(compare)
add_subdirectory(cli)
add_subdirectory(robustness)
add_subdirectory(golden)
if(CELRAY_BUILD_PYTHON)
  add_subdirectory(python)
  add_subdirectory(blender)
endif()
# The sanitized build is a test build, not a package: its library needs the sanitizer runtime in
# every program that links it, which an outside project does not have.
if(NOT CELRAY_SANITIZE)
  add_subdirectory(package)
endif()
