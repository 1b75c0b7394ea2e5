# Run as `cmake -DOUTPUT=... -DINPUTS="a;b" -P embed_shaders.cmake`: writes a C++ file that defines
# one null-terminated char array per shader, so the celray binary carries its shaders and does not
# depend on the source tree at run time. Bytes are written as hex so any file content is safe.
cmake_minimum_required(VERSION 3.25)
set(body "// Generated from toon/raster/shaders by embed_shaders.cmake; do not edit.\n")
string(APPEND body "#include \"toon/raster/embedded_shaders.hpp\"\n\nnamespace celray::raster::embedded {\n")
foreach(input IN LISTS INPUTS)
  get_filename_component(name "${input}" NAME)
  string(MAKE_C_IDENTIFIER "${name}" identifier)
  file(READ "${input}" hex HEX)
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
  string(REGEX REPLACE "((0x[0-9a-f][0-9a-f],){16})" "\\1\n    " bytes "${bytes}")
  string(APPEND body "const char ${identifier}[] = {\n    ${bytes}0x00};\n")
endforeach()
string(APPEND body "\n}  // namespace celray::raster::embedded\n")
# Only touch the output when it changes, so an unrelated reconfigure does not rebuild it.
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" previous)
  if(previous STREQUAL body)
    return()
  endif()
endif()
file(WRITE "${OUTPUT}" "${body}")
