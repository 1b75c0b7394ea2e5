# The include check: every #include in toon/, tracer/ and examples/ must point down the layers.
#
#   cmake -DROOT=<source tree> -P check_layers.cmake
#
# Prints one line per violation ("<file>: includes <header>: <rule>") and fails if there is any.
#
# The layers, each a folder, and the folders each may include (besides itself and the public
# headers of its side). toon/ never includes tracer/; the public headers (toon/include,
# tracer/include) include only public headers, the standard library and GLM.
cmake_minimum_required(VERSION 3.25)
set(allowed_toon/base "")
set(allowed_toon/shading "toon/base")
set(allowed_toon/mesh "toon/base")
set(allowed_toon/scene "toon/base;toon/shading;toon/mesh")
set(allowed_toon/image "toon/base;toon/shading")
set(allowed_toon/raster "toon/base;toon/shading;toon/mesh;toon/scene;toon/image")
set(toon_all "toon/base;toon/shading;toon/mesh;toon/scene;toon/image;toon/raster")
set(allowed_tracer/embree "${toon_all}")
set(allowed_tracer/compare "${toon_all};tracer/embree")
set(allowed_tracer/bench "${toon_all};tracer/embree")
set(allowed_tracer/cli "${toon_all};tracer/embree;tracer/compare;tracer/bench")
set(allowed_tracer/library "${toon_all};tracer/embree;tracer/compare")
# The Python module binds the public API only: its own folder and <celray/...>.
set(allowed_tracer/python "")
set(layers toon/base toon/shading toon/mesh toon/scene toon/image toon/raster
    tracer/embree tracer/compare tracer/bench tracer/cli tracer/library tracer/python)

# Third-party headers that belong to one folder only (prefix of the <...> path).
set(owner_embree3 "tracer/embree")
set(owner_EGL "toon/raster")
set(owner_GL "toon/raster")
set(owner_OpenMesh "toon/mesh")
set(owner_OpenImageIO "toon/image")
set(owner_CLI "tracer/cli")
set(owner_pybind11 "tracer/python")
set(owner_tiny_gltf.h "toon/mesh")

if(NOT ROOT)
  message(FATAL_ERROR "usage: cmake -DROOT=<source tree> -P check_layers.cmake")
endif()

set(violations "")
macro(violation file header why)
  list(APPEND violations "${file}: includes ${header}: ${why}")
endmacro()

file(GLOB_RECURSE sources RELATIVE ${ROOT}
     ${ROOT}/toon/*.hpp ${ROOT}/toon/*.cpp ${ROOT}/toon/*.inc ${ROOT}/toon/*.h
     ${ROOT}/tracer/*.hpp ${ROOT}/tracer/*.cpp ${ROOT}/tracer/*.inc ${ROOT}/tracer/*.h
     ${ROOT}/examples/*.hpp ${ROOT}/examples/*.cpp)
set(checked 0)
foreach(file IN LISTS sources)
  # The folder (layer) of the file: toon/include and tracer/include are the public sides.
  string(REGEX MATCH "^(toon|tracer)/[^/]+" folder "${file}")
  string(REGEX MATCH "^(toon|tracer|examples)" side "${file}")
  file(STRINGS ${ROOT}/${file} includes REGEX "^[ \t]*#[ \t]*include")
  foreach(line IN LISTS includes)
    math(EXPR checked "${checked} + 1")
    if(line MATCHES "#[ \t]*include[ \t]*\"([^\"]+)\"")
      set(header "${CMAKE_MATCH_1}")
      set(shown "\"${header}\"")
      if(side STREQUAL "examples")
        violation(${file} ${shown} "examples use only the public headers <celray/...>")
        continue()
      endif()
      if(folder MATCHES "/include$")
        violation(${file} ${shown} "a public header includes only public headers")
        continue()
      endif()
      string(REGEX MATCH "^(toon|tracer)/[^/]+" target "${header}")
      if(NOT target)
        # A file of the same folder by a relative name (lane_kernels.inc) or a generated one.
        if(NOT EXISTS ${ROOT}/${folder}/${header} AND NOT header MATCHES "^embedded_")
          violation(${file} ${shown} "internal headers are named by their path from the project root")
        endif()
        continue()
      endif()
      if(side STREQUAL "toon" AND header MATCHES "^tracer/")
        violation(${file} ${shown} "toon/ never includes tracer/ (the layers point one way)")
        continue()
      endif()
      if(target STREQUAL folder)
        continue()
      endif()
      if(NOT folder IN_LIST layers)
        violation(${file} ${shown} "${folder} is not a layer this check knows; add it to tests/layers/check_layers.cmake")
        continue()
      endif()
      if(NOT target IN_LIST allowed_${folder})
        violation(${file} ${shown} "${folder} may include only ${allowed_${folder}}")
      endif()
    elseif(line MATCHES "#[ \t]*include[ \t]*<([^>]+)>")
      set(header "${CMAKE_MATCH_1}")
      set(shown "<${header}>")
      string(REGEX MATCH "^[^/]+" top "${header}")
      if(header MATCHES "^celray/")
        # A public header of tracer/ is not visible to toon/.
        if(side STREQUAL "toon" AND NOT EXISTS ${ROOT}/toon/include/${header})
          violation(${file} ${shown} "toon/ sees only the public headers of toon/include")
        endif()
        continue()
      endif()
      if(folder MATCHES "/include$" OR side STREQUAL "examples")
        # Public headers and examples: the standard library and GLM only.
        if(NOT header MATCHES "^glm/" AND (header MATCHES "/" OR header MATCHES "\\."))
          violation(${file} ${shown} "the public API shows only <celray/...>, GLM and the standard library")
        endif()
        continue()
      endif()
      if(DEFINED owner_${top} AND NOT folder STREQUAL owner_${top})
        violation(${file} ${shown} "${top} headers belong to ${owner_${top}} only")
      elseif(top STREQUAL "OpenImageIO" AND NOT header STREQUAL "OpenImageIO/oiioversion.h"
             AND NOT file MATCHES "^toon/image/oiio_[^/]*$")
        # Only the image module (loaded on demand, toon/image/image_library.hpp) links OpenImageIO:
        # its code is in toon/image/oiio_*.cpp; the rest of the folder sees the version header only.
        violation(${file} ${shown} "OpenImageIO is the image module's (toon/image/oiio_*.cpp), elsewhere only <OpenImageIO/oiioversion.h>")
      endif()
    endif()
  endforeach()
endforeach()

list(LENGTH sources files)
list(LENGTH violations count)
if(count GREATER 0)
  foreach(v IN LISTS violations)
    message("${v}")
  endforeach()
  message(FATAL_ERROR "layers: ${count} include(s) cross a layer the wrong way (${files} files, ${checked} includes checked)")
endif()
message("layers: ${files} files, ${checked} includes, all pointing down")
