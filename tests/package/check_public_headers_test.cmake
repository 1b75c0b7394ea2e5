# The public-header check on a tree with one problem of each kind: it must fail and name each.
#
#   cmake -DCHECK=<check_public_headers.cmake> -DWORK=<scratch folder> -P check_public_headers_test.cmake
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/toon/include/celray ${WORK}/tracer/include/celray ${WORK}/tracer/library)
file(WRITE ${WORK}/toon/include/celray/listed.hpp "#pragma once\nint listed();\n")
file(WRITE ${WORK}/toon/include/celray/unlisted.hpp "#pragma once\nint unlisted();\n")
file(WRITE ${WORK}/toon/include/celray/parser.hpp "#pragma once\n#include <string>\nenum class Mode { A };\nbool parseMode(const std::string& name, Mode& out);\n")
file(WRITE ${WORK}/tracer/include/celray/thrower.hpp "#pragma once\n// Throws std::invalid_argument for an unknown name.\nint byName();\n")
file(WRITE ${WORK}/tracer/include/celray/messages.hpp "#pragma once\n// Returns an empty string on success, otherwise what is wrong.\nint check();\n")
file(WRITE ${WORK}/tracer/include/celray/celray.hpp
     "#pragma once\n#include <celray/listed.hpp>\n#include <celray/parser.hpp>\n#include <celray/thrower.hpp>\n#include <celray/messages.hpp>\n#include <celray/folded.hpp>\n")
file(WRITE ${WORK}/tracer/library/README.md
     "# lib\n- `<celray/listed.hpp>`: listed\n- `<celray/parser.hpp>`: p\n- `<celray/thrower.hpp>`: t\n- `<celray/messages.hpp>`: m\n- `<celray/celray.hpp>`: all\n")
execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${WORK} -P ${CHECK} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
if(rc EQUAL 0)
  message(FATAL_ERROR "the check passed a tree with problems:\n${all}")
endif()
foreach(expected
    "celray.hpp: does not include <celray/unlisted.hpp>"
    "README.md: does not list <celray/unlisted.hpp>"
    "parser.hpp: declares a name parser"
    "thrower.hpp: names std::invalid_argument"
    "messages.hpp: returns a message string"
    "includes <celray/folded.hpp>, which is not a public header")
  string(FIND "${all}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the check did not report \"${expected}\":\n${all}")
  endif()
endforeach()
foreach(clean "does not include <celray/listed.hpp>" "does not list <celray/listed.hpp>" "listed.hpp: declares")
  string(FIND "${all}" "${clean}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "the check reported a header that has no problem (\"${clean}\"):\n${all}")
  endif()
endforeach()
message("the check reports each kind of problem")
