# What a user of the installed package does, from outside the source tree:
#   cmake --install BUILD --prefix PREFIX
#   cmake -S examples -B OUT -DCMAKE_PREFIX_PATH=PREFIX && cmake --build OUT
#   OUT/quick_start scenes/default.json FOLDER
# and that the public headers pull in no Embree, OpenGL/EGL, OpenMesh or OpenImageIO header.
#
#   cmake -DBUILD=<build> -DSOURCE=<source> -DWORK=<scratch> -DCXX=<compiler> -DLIBDIR=<lib> -P package_test.cmake
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(output "${out}${err}" PARENT_SCOPE)
endfunction()

run("install" ${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})
foreach(installed bin/celray include/celray/celray.hpp lib/cmake/celray/celrayConfig.cmake ${LIBDIR}/libcelray_oiio.so)
  if(NOT EXISTS ${prefix}/${installed})
    message(FATAL_ERROR "the install has no ${installed}")
  endif()
endforeach()
# The installed program finds the installed image module (bin/../lib), not the build tree's: an
# EXR needs it, and the dynamic loader's record names the file it opened.
file(MAKE_DIRECTORY ${WORK}/module)
execute_process(COMMAND ${CMAKE_COMMAND} -E env LD_DEBUG=files ${prefix}/bin/celray render ${SOURCE}/scenes/default.json
                        --size 32x18 -o ${WORK}/module/out.exr
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
file(REAL_PATH ${prefix}/${LIBDIR}/libcelray_oiio.so installed_module)
if(NOT rc EQUAL 0 OR NOT EXISTS ${WORK}/module/out.exr)
  message(FATAL_ERROR "the installed celray could not write an EXR (${rc}):\n${out}")
endif()
string(FIND "${out}" "file=${installed_module}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the installed celray did not load the installed ${installed_module}:\n${out}")
endif()
if(EXISTS ${prefix}/include/tracer OR EXISTS ${prefix}/include/toon OR EXISTS ${prefix}/include/tests)
  message(FATAL_ERROR "the install exposes private headers under ${prefix}/include")
endif()

# Every header the umbrella header reaches, as the compiler resolves them.
run("preprocessing <celray/celray.hpp>" ${CXX} -std=c++17 -M -I${prefix}/include ${prefix}/include/celray/celray.hpp)
foreach(private embree3 EGL/ GL/ OpenMesh OpenImageIO tbb/ nlohmann CLI/)
  string(FIND "${output}" "${private}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "<celray/celray.hpp> includes a ${private} header:\n${output}")
  endif()
endforeach()

# The examples as an outside project, found through find_package(celray) alone.
run("configuring examples/ against the install" ${CMAKE_COMMAND} -S ${SOURCE}/examples -B ${WORK}/examples
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run("building examples/" ${CMAKE_COMMAND} --build ${WORK}/examples --parallel 2)
file(MAKE_DIRECTORY ${WORK}/out)
run("quick_start" ${WORK}/examples/quick_start ${SOURCE}/scenes/default.json ${WORK}/out)
if(NOT output MATCHES "0 pixels unexplained: passed")
  message(FATAL_ERROR "quick_start did not pass its comparison:\n${output}")
endif()
foreach(image trace.png raster.png)
  if(NOT EXISTS ${WORK}/out/${image})
    message(FATAL_ERROR "quick_start wrote no ${image}")
  endif()
endforeach()
# The README's program as it is: it reads scene.json and writes out.png in the working folder.
file(MAKE_DIRECTORY ${WORK}/readme)
file(COPY_FILE ${SOURCE}/scenes/default.json ${WORK}/readme/scene.json)
file(COPY ${SOURCE}/scenes/meshes DESTINATION ${WORK}/readme)
execute_process(COMMAND ${WORK}/examples/readme WORKING_DIRECTORY ${WORK}/readme RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT EXISTS ${WORK}/readme/out.png)
  message(FATAL_ERROR "the README's program failed (${rc}):\n${out}")
endif()
# The Python module, installed: it imports from the prefix alone (libcelray through its RPATH,
# not the build tree's) and runs the README's Python example.
if(PYTHON)
  file(GLOB module ${prefix}/${PYTHON_DIR}/celray*.so)
  if(NOT module)
    message(FATAL_ERROR "the install has no Python module under ${prefix}/${PYTHON_DIR}")
  endif()
  file(MAKE_DIRECTORY ${WORK}/readme/out ${WORK}/readme/scenes)
  file(COPY_FILE ${SOURCE}/scenes/default.json ${WORK}/readme/scenes/default.json)
  file(COPY ${SOURCE}/scenes/meshes DESTINATION ${WORK}/readme/scenes)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${prefix}/${PYTHON_DIR} PYTHONDONTWRITEBYTECODE=1
                          ${PYTHON} -c "import celray; print(celray.__file__); s = celray.load_scene('scenes/default.json'); celray.write_image(celray.render(s), 'out/python.png')"
                  WORKING_DIRECTORY ${WORK}/readme RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT EXISTS ${WORK}/readme/out/python.png)
    message(FATAL_ERROR "the installed Python module failed (${rc}):\n${out}\n${err}")
  endif()
  string(FIND "${out}" "${prefix}/${PYTHON_DIR}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "python imported celray from elsewhere: ${out}")
  endif()
  execute_process(COMMAND ldd ${module} OUTPUT_VARIABLE linked)
  string(REGEX MATCH "libcelray[^ ]* => ([^ ]+)" found "${linked}")
  set(library "${CMAKE_MATCH_1}")
  if(library)
    file(REAL_PATH "${library}" library)
    file(REAL_PATH "${prefix}" real_prefix)
  endif()
  if(NOT library OR NOT library MATCHES "^${real_prefix}/")
    message(FATAL_ERROR "the installed module does not load the installed libcelray:\n${linked}")
  endif()
endif()
run("trace_beside_raster" ${WORK}/examples/trace_beside_raster ${WORK}/out/beside.png)
run("make_meshes" ${WORK}/examples/make_meshes ${WORK}/out)
# passes_sheet reads the passes back through the public API: every pass of a render with lines,
# shadows and alpha on gets its tile, in kAovPassNames' order.
run("render --aov" ${prefix}/bin/celray render ${SOURCE}/scenes/default.json --size 64x36 --alpha --lines --shadows
    -o ${WORK}/out/passes_beauty.exr --aov ${WORK}/out/passes.exr)
run("passes_sheet" ${WORK}/examples/passes_sheet ${WORK}/out/passes.exr ${WORK}/out/passes_sheet.png 4)
if(NOT output STREQUAL "RGBA A Z N intensity band line shadow objectId materialId CryptoObject CryptoMaterial\n")
  message(FATAL_ERROR "passes_sheet did not lay out every pass: ${output}")
endif()
# 4 columns and 3 rows of 64x36 tiles, 4-pixel gaps: 268x116.
file(READ ${WORK}/out/passes_sheet.png header LIMIT 24 HEX)
if(NOT header MATCHES "^89504e470d0a1a0a0000000d494844520000010c00000074$")
  message(FATAL_ERROR "passes_sheet.png is not a 268x116 PNG (header ${header})")
endif()
message("package: installed, examples built against it, quick_start: ${output}")
