# The include check must fail on each kind of wrong include: a small tree with one of each is
# checked, and every violation must be named in the output.
#
#   cmake -DCHECK=<check_layers.cmake> -DWORK=<scratch folder> -P check_layers_test.cmake
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK})
function(write path text)
  file(WRITE ${WORK}/${path} "${text}\n")
endfunction()
write(toon/include/celray/scene.hpp "#include <vector>\n#include <glm/glm.hpp>")
write(tracer/include/celray/trace.hpp "#include <celray/scene.hpp>")
write(toon/mesh/good.cpp "#include <celray/scene.hpp>\n#include \"toon/base/error.hpp\"\n#include <OpenMesh/Core/IO/MeshIO.hh>")
write(toon/mesh/up.cpp "#include \"tracer/embree/renderer.hpp\"")
write(toon/mesh/sideways.cpp "#include \"toon/scene/framing.hpp\"")
write(toon/scene/tracer_public.cpp "#include <celray/trace.hpp>")
write(toon/image/embree.cpp "#include <embree3/rtcore.h>")
write(toon/include/celray/leak.hpp "#include \"toon/mesh/openmesh/mesh_file_walk.hpp\"")
write(tracer/include/celray/gl.hpp "#include <GL/glcorearb.h>")
write(toon/image/oiio_module.cpp "#include <OpenImageIO/imageio.h>")
write(toon/image/version.cpp "#include <OpenImageIO/oiioversion.h>")
write(toon/image/image_file.cpp "#include <OpenImageIO/imageio.h>")
write(examples/private.cpp "#include \"tracer/embree/bvh/embree_impl.hpp\"")
execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${WORK} -P ${CHECK} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
set(expected
    "toon/mesh/up.cpp: includes \"tracer/embree/renderer.hpp\": toon/ never includes tracer/"
    "toon/mesh/sideways.cpp: includes \"toon/scene/framing.hpp\": toon/mesh may include only toon/base"
    "toon/scene/tracer_public.cpp: includes <celray/trace.hpp>: toon/ sees only the public headers"
    "toon/image/embree.cpp: includes <embree3/rtcore.h>: embree3 headers belong to tracer/embree only"
    "toon/include/celray/leak.hpp: includes \"toon/mesh/openmesh/mesh_file_walk.hpp\": a public header includes only public headers"
    "tracer/include/celray/gl.hpp: includes <GL/glcorearb.h>: the public API shows only"
    "examples/private.cpp: includes \"tracer/embree/bvh/embree_impl.hpp\": examples use only the public headers"
    "toon/image/image_file.cpp: includes <OpenImageIO/imageio.h>: OpenImageIO is the image module's"
    "layers: 8 include(s) cross a layer the wrong way")
if(rc EQUAL 0)
  message(FATAL_ERROR "the check passed a tree with wrong includes:\n${out}")
endif()
foreach(line IN LISTS expected)
  string(FIND "${out}" "${line}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the check did not report: ${line}\nit said:\n${out}")
  endif()
endforeach()
message("layers check: all 8 wrong includes reported, and the good ones passed")
