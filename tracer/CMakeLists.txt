# tracer/: Embree and everything above it. It may include toon/; toon/ never includes it.
#   embree -> compare -> bench -> cli, and the installable library celray::celray (and, on it,
#   the Python module in python/); blender/ the Blender add-on (Python, on that module)
add_subdirectory(embree)
add_subdirectory(compare)
add_subdirectory(bench)
add_subdirectory(cli)
add_subdirectory(library)
if(CELRAY_BUILD_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(blender)
