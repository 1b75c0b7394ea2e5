# Programs that use only the public API (<celray/...>, celray::celray), as a host program would.
# Built with the project, or on their own against an installed celray:
#     cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-examples
cmake_minimum_required(VERSION 3.25)
project(celray_examples LANGUAGES CXX)
if(NOT TARGET celray::celray)
  find_package(celray REQUIRED)
endif()

foreach(example readme quick_start trace_beside_raster make_meshes passes_sheet)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE celray::celray)
  target_compile_options(${example} PRIVATE -Wall -Wextra)
endforeach()
