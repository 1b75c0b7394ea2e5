# The Blender add-on, headless: each test is a script run by `blender -b --factory-startup` with
# the built add-on enabled (tracer/blender's scripts folder as BLENDER_USER_SCRIPTS, --addons) and
# the built celray module on PYTHONPATH (which Blender reads with --python-use-system-env). A
# failed check raises, and --python-exit-code makes that the test's exit status.
find_program(BLENDER_EXECUTABLE blender)
if(NOT BLENDER_EXECUTABLE)
  message(WARNING "blender not found: the Blender add-on tests are not registered (setup.sh installs Debian's blender)")
  return()
endif()

set(blender_tests
    ExportArrays:test_export_arrays.py
    FactoryCube:test_factory_cube.py
    CommandLine:test_command_line.py
    SceneMatchesJson:test_scene_matches_json.py
    EvaluatedGeometry:test_evaluated_geometry.py
    ToonSettings:test_toon_settings.py
    MaterialsLights:test_materials_lights.py
    Passes:test_passes.py
    AovFile:test_aov_file.py
    CelPreset:test_cel_preset.py
    Panels:test_panels.py
    Viewport:test_viewport.py
    Animation:test_animation.py)
foreach(entry IN LISTS blender_tests)
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 script)
  add_test(NAME Blender.${name}
           COMMAND ${BLENDER_EXECUTABLE} -b --factory-startup --python-use-system-env
                   --python-exit-code 1 --addons celray_toon
                   --python ${CMAKE_CURRENT_SOURCE_DIR}/${script})
  set_tests_properties(Blender.${name} PROPERTIES
      TIMEOUT 300
      LABELS blender
      ENVIRONMENT "BLENDER_USER_SCRIPTS=${PROJECT_BINARY_DIR}/tracer/blender/scripts;BLENDER_USER_CONFIG=${CMAKE_CURRENT_BINARY_DIR}/config;PYTHONPATH=${PROJECT_BINARY_DIR}/python")
endforeach()

# celray's line art against Freestyle's on welded Wuson and the bunny (issue 23 item 7): recall and
# precision within 2 px, printed, held to the issue's bar (recall 0.95 at precision 0.90 on every
# view; the code reaches 0.98 / 0.97 or more), and the pair pictures written to freestyle/ in this
# build folder. The kinds are an argument: outline, contour and depth at a small depthThreshold
# (tracer/bench/README.md gives outline+contour alone as well).
# Wuson is Debian's assimp-testmodels' OBJ; the test fails (rather than skips) when it is missing.
add_test(NAME Blender.FreestyleAgreement
         COMMAND ${BLENDER_EXECUTABLE} -b --factory-startup --python-use-system-env
                 --python-exit-code 1 --addons celray_toon
                 --python ${CMAKE_CURRENT_SOURCE_DIR}/test_freestyle_agreement.py --
                 --out ${CMAKE_CURRENT_BINARY_DIR}/freestyle
                 --kinds outline,contour
                 --min-recall 0.95 --min-precision 0.90)
set_tests_properties(Blender.FreestyleAgreement PROPERTIES
    TIMEOUT 300
    LABELS blender
    ENVIRONMENT "BLENDER_USER_SCRIPTS=${PROJECT_BINARY_DIR}/tracer/blender/scripts;BLENDER_USER_CONFIG=${CMAKE_CURRENT_BINARY_DIR}/config;PYTHONPATH=${PROJECT_BINARY_DIR}/python")

# The same on a scan-like noisy blob made by the script (scan_mesh), celray under `cel`'s defaults:
# its minLength drops the short dashes Freestyle draws along the noisy silhouette (recall 93.8 %,
# precision 100 %); held to floors under those.
add_test(NAME Blender.FreestyleAgreementScan
         COMMAND ${BLENDER_EXECUTABLE} -b --factory-startup --python-use-system-env
                 --python-exit-code 1 --addons celray_toon
                 --python ${CMAKE_CURRENT_SOURCE_DIR}/test_freestyle_agreement.py --
                 --out ${CMAKE_CURRENT_BINARY_DIR}/freestyle
                 --kinds outline,contour,depth --depth-threshold 0.005
                 --models scan --min-recall 0.90 --min-precision 0.95)
set_tests_properties(Blender.FreestyleAgreementScan PROPERTIES
    TIMEOUT 300
    LABELS blender
    ENVIRONMENT "BLENDER_USER_SCRIPTS=${PROJECT_BINARY_DIR}/tracer/blender/scripts;BLENDER_USER_CONFIG=${CMAKE_CURRENT_BINARY_DIR}/config;PYTHONPATH=${PROJECT_BINARY_DIR}/python")
