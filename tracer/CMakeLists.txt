# tracer/: Embree and everything above it. It may include toon/; toon/ never includes it.
#   embree -> compare -> bench -> cli, and the installable library celray::celray; blender/ the
#   Blender add-on (Python)
add_subdirectory(embree)
add_subdirectory(compare)
add_subdirectory(bench)
add_subdirectory(cli)
add_subdirectory(library)
add_subdirectory(blender)
