cmake_minimum_required(VERSION 3.25)
project(celray VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CELRAY_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CELRAY_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(CELRAY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The Python module is loaded into an interpreter that is not built with the sanitizers (their
# runtime must come first in a process), so the sanitizer and fuzzer builds leave it out.
if(CELRAY_SANITIZE OR CELRAY_BUILD_FUZZERS)
  set(python_default OFF)
else()
  set(python_default ON)
endif()
option(CELRAY_BUILD_PYTHON "Build the celray Python module (pybind11) and its tests" ${python_default})

if(CELRAY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CELRAY_BUILD_FUZZERS)
  # libFuzzer's coverage instrumentation and the sanitizers on every library the targets link.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings are per target so that third-party headers stay quiet.
add_library(celray_warnings INTERFACE)
target_compile_options(celray_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers)

find_package(glm REQUIRED)
find_package(TBB REQUIRED)
find_package(embree 3.13 REQUIRED)
# Debian's OpenImageIO config names /usr/include/opencv4 as an include folder even when OpenCV's
# headers are not installed, which CMake rejects; celray uses no OpenCV, so the imported target is
# built from the library files instead. Only the image module (toon/image) links it: it is loaded
# with dlopen when a run needs a format other than PNG, never at start-up.
find_path(OIIO_INCLUDE_DIR OpenImageIO/imageio.h REQUIRED)
find_library(OIIO_LIBRARY OpenImageIO REQUIRED)
find_library(OIIO_UTIL_LIBRARY OpenImageIO_Util REQUIRED)
add_library(celray_oiio INTERFACE)
target_include_directories(celray_oiio SYSTEM INTERFACE ${OIIO_INCLUDE_DIR})
target_link_libraries(celray_oiio INTERFACE ${OIIO_LIBRARY} ${OIIO_UTIL_LIBRARY})
find_package(OpenMesh REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
if(CELRAY_BUILD_PYTHON)
  # Debian's own Python by default: the one python3-numpy is installed for and Blender runs, even
  # where another python3 comes first on PATH. -DPython3_EXECUTABLE=... picks another.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the celray module is built for")
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.10 CONFIG REQUIRED)
endif()

include(GNUInstallDirs)

# In-tree targets include private headers by their path from the project root ("toon/mesh/...")
# and public ones as <celray/...>. celray_internal is never exported: a host program sees only the
# public headers, through celray::celray. tests/layers checks which folder may include which.
add_library(celray_internal INTERFACE)
target_include_directories(celray_internal INTERFACE ${PROJECT_SOURCE_DIR})
add_library(celray_public_headers INTERFACE)
target_include_directories(celray_public_headers INTERFACE
    ${PROJECT_SOURCE_DIR}/toon/include ${PROJECT_SOURCE_DIR}/tracer/include)

# celray_library(NAME SOURCES...): one layer folder's static library, with the celray:: alias.
function(celray_library name)
  add_library(${name} STATIC ${ARGN})
  string(REPLACE "celray_" "" short ${name})
  add_library(celray::${short} ALIAS ${name})
  target_link_libraries(${name} PUBLIC celray_public_headers PRIVATE celray_warnings celray_internal)
endfunction()

add_subdirectory(toon)
add_subdirectory(tracer)
add_subdirectory(examples)
include(cmake/install.cmake)

if(CELRAY_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

if(CELRAY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
