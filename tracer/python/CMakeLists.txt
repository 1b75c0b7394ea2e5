# The `celray` Python module (pybind11): the public API (celray::celray, <celray/...>) for Python
# scripts and Blender. It links the shared library a C++ host links, so it sees nothing a host does
# not. Built into build/python (PYTHONPATH=build/python) and installed into CELRAY_PYTHON_INSTALL_DIR.
pybind11_add_module(celray_python MODULE NO_EXTRAS
    module.cpp python_values.cpp scene_keys.cpp scene_settings.cpp line_style_binding.cpp light_binding.cpp toon_binding.cpp schema_binding.cpp
    scene_binding.cpp image_settings.cpp mesh_objects.cpp background_work.cpp trace_scene_binding.cpp render_binding.cpp image_binding.cpp
    svg_binding.cpp animation_binding.cpp)
target_link_libraries(celray_python PRIVATE celray::celray celray_warnings)
# Its own headers by their path from the project root, as everywhere; tests/layers holds it to
# those and the public <celray/...> ones.
target_include_directories(celray_python PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(celray_python PROPERTIES
    OUTPUT_NAME celray
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)

# Installed beside libcelray: the module finds it relative to itself, wherever the prefix is.
set(CELRAY_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where cmake --install puts the Python module, relative to the prefix (Debian's layout: on sys.path for a /usr prefix)")
file(RELATIVE_PATH module_to_lib /${CELRAY_PYTHON_INSTALL_DIR} /${CMAKE_INSTALL_LIBDIR})
set_target_properties(celray_python PROPERTIES INSTALL_RPATH "$ORIGIN/${module_to_lib}")
install(TARGETS celray_python LIBRARY DESTINATION ${CELRAY_PYTHON_INSTALL_DIR})
