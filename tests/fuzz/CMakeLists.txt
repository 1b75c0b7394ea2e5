# libFuzzer targets. Configure a separate build folder with clang, for example
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCELRAY_BUILD_FUZZERS=ON -DCELRAY_BUILD_TESTS=OFF
#   cmake --build build-fuzz --target fuzz_scene_file fuzz_mesh_loader fuzz_obj fuzz_gltf
# The top-level CMakeLists.txt instruments every library for coverage and the sanitizers when
# CELRAY_BUILD_FUZZERS is on; see README.md here for running them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CELRAY_BUILD_FUZZERS needs clang (libFuzzer): configure with CC=clang CXX=clang++")
endif()

function(celray_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE celray_scene celray_mesh celray_embree celray_warnings celray_internal)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

celray_fuzzer(fuzz_scene_file)
celray_fuzzer(fuzz_mesh_loader)
# celray's own OBJ reader and the MTL step (obj_parse.hpp, obj_materials.hpp)
celray_fuzzer(fuzz_obj)
celray_fuzzer(fuzz_gltf)
