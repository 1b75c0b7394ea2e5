# The Python module's tests: Python's own unittest, one CTest test per file, run by the Python the
# module is built for, with PYTHONPATH at the built module (and no .pyc written into the sources).
set(python_tests
    ReadmeExample:test_readme_example
    SceneFromArrays:test_scene_from_arrays
    RasterBackend:test_raster_backend
    Errors:test_errors
    Threads:test_threads
    Compare:test_compare
    ToonModel:test_toon_model
    Lights:test_lights
    Outputs:test_outputs
    Svg:test_svg
    LineFlicker:test_line_flicker
    TraceScene:test_trace_scene
    Animation:test_animation
    Frames:test_frames
    StyleOverrides:test_style_overrides
    LineStyle:test_line_style)
foreach(entry IN LISTS python_tests)
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 file)
  add_test(NAME Python.${name} COMMAND ${Python3_EXECUTABLE} -m unittest -v ${file} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(Python.${name} PROPERTIES TIMEOUT 300 ENVIRONMENT
      "PYTHONPATH=$<TARGET_FILE_DIR:celray_python>;PYTHONDONTWRITEBYTECODE=1;CELRAY_EXE=$<TARGET_FILE:celray>;CELRAY_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endforeach()
