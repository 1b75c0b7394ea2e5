# toon/: the seed's world. Nothing here includes tracer/ (tests/layers checks it). One static
# library per folder, each linking only the folders below it:
#   base -> shading -> mesh -> scene -> image -> raster
add_subdirectory(base)
add_subdirectory(shading)
add_subdirectory(mesh)
add_subdirectory(scene)
add_subdirectory(image)
add_subdirectory(raster)
