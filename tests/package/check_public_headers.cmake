# The public API's shape over a source tree:
#   * <celray/celray.hpp> includes every public header (toon/include/celray, tracer/include/celray):
#     the one include that gives everything;
#   * tracer/library/README.md lists every public header, as `<celray/NAME>` at the start of a line;
#   * one error convention, celray::Error: no public header declares a `bool parseX(...)` name
#     parser (those are private to the reader and the command line), names std::invalid_argument,
#     or returns a message string instead of throwing ("empty string on success", "otherwise why").
#
#   cmake -DROOT=<source tree> -P check_public_headers.cmake
#
# Prints one line per problem ("<file>: <what>") and fails if there is any.
cmake_minimum_required(VERSION 3.25)
if(NOT ROOT)
  message(FATAL_ERROR "usage: cmake -DROOT=<source tree> -P check_public_headers.cmake")
endif()

file(GLOB headers RELATIVE ${ROOT} ${ROOT}/toon/include/celray/*.hpp ${ROOT}/tracer/include/celray/*.hpp)
set(umbrella tracer/include/celray/celray.hpp)
set(doc tracer/library/README.md)
set(problems "")
if(NOT EXISTS ${ROOT}/${umbrella})
  list(APPEND problems "${umbrella}: missing")
  set(umbrella_text "")
else()
  file(READ ${ROOT}/${umbrella} umbrella_text)
endif()
if(NOT EXISTS ${ROOT}/${doc})
  list(APPEND problems "${doc}: missing")
  set(doc_text "")
else()
  file(READ ${ROOT}/${doc} doc_text)
endif()

foreach(header IN LISTS headers)
  get_filename_component(name ${header} NAME)
  if(NOT header STREQUAL umbrella)
    string(REGEX MATCH "#include <celray/${name}>" included "${umbrella_text}")
    if(NOT included)
      list(APPEND problems "${umbrella}: does not include <celray/${name}>")
    endif()
  endif()
  string(REGEX MATCH "(^|\n)- `<celray/${name}>`" listed "${doc_text}")
  if(NOT listed)
    list(APPEND problems "${doc}: does not list <celray/${name}> (a line \"- `<celray/${name}>`: ...\")")
  endif()
  file(STRINGS ${ROOT}/${header} lines)
  foreach(line IN LISTS lines)
    if(line MATCHES "^[ \t]*bool[ \t]+parse[A-Za-z0-9_]*[ \t]*\\(")
      list(APPEND problems "${header}: declares a name parser: it belongs to a private header, a public function throws celray::Error")
    elseif(line MATCHES "invalid_argument")
      list(APPEND problems "${header}: names std::invalid_argument: a public function throws celray::Error")
    elseif(line MATCHES "empty string on success|[Ee]mpty when .*otherwise why")
      list(APPEND problems "${header}: returns a message string: a public function throws celray::Error")
    endif()
  endforeach()
endforeach()

# The umbrella includes only what exists (a folded header must leave it too).
string(REGEX MATCHALL "#include <celray/[^>]+>" includes "${umbrella_text}")
foreach(line IN LISTS includes)
  string(REGEX REPLACE "#include <celray/([^>]+)>" "\\1" name "${line}")
  if(NOT EXISTS ${ROOT}/toon/include/celray/${name} AND NOT EXISTS ${ROOT}/tracer/include/celray/${name})
    list(APPEND problems "${umbrella}: includes <celray/${name}>, which is not a public header")
  endif()
endforeach()

list(LENGTH headers count)
if(problems)
  list(LENGTH problems n)
  list(JOIN problems "\n" text)
  message("${text}")
  message(FATAL_ERROR "${n} problems with the public headers")
endif()
message("${count} public headers: all in ${umbrella} and ${doc}; no name parser, std::invalid_argument or message string")
