# Bad input, faults and interrupts, through the command line as a user meets them.
celray_test(bad_input_test SOURCES bad_input_test.cpp)
if(CELRAY_SANITIZE)
  target_compile_definitions(bad_input_test PRIVATE CELRAY_SANITIZED=1)
endif()
# Hostile glTF files written in code: wrapped offsets, image views, FIFOs, sparse-only accessors,
# oversized and outside-the-folder buffers, escape sequences in names, cycles, long data URIs.
celray_test(hostile_gltf_test SOURCES hostile_gltf_test.cpp)
if(CELRAY_SANITIZE)
  target_compile_definitions(hostile_gltf_test PRIVATE CELRAY_SANITIZED=1)
endif()
celray_test(atomic_output_test SOURCES atomic_output_test.cpp LIBS celray_mesh)
# Inputs the fuzzers found (inputs/mesh, inputs/scene), replayed with the refusal each must give.
celray_test(regression_inputs_test SOURCES regression_inputs_test.cpp)
# Debian's assimp-testmodels; the test fails (rather than skips) when the folder is missing.
find_path(CELRAY_ASSIMP_MODELS NAMES OBJ/box.obj PATHS /usr/share/assimp/models NO_DEFAULT_PATH
          DOC "models folder of Debian's assimp-testmodels package")
celray_test(corpus_assimp_test SOURCES corpus_assimp_test.cpp)
target_compile_definitions(corpus_assimp_test PRIVATE CELRAY_ASSIMP_MODELS="${CELRAY_ASSIMP_MODELS}")
# Signals besides Ctrl-C (HUP, PIPE, QUIT, XFSZ), a late interrupt, stale temporaries.
celray_test(signals_test SOURCES signals_test.cpp LIBS celray_mesh)
# compare -o DIR: the six files replaced as a set.
celray_test(compare_output_test SOURCES compare_output_test.cpp)
# Input quoted in messages: control characters escaped, long input cut.
celray_test(echoed_input_test SOURCES echoed_input_test.cpp LIBS celray_base)
# Every image format byte-identical from run to run (no wall-clock time in TIFF or EXR).
celray_test(reproducible_output_test SOURCES reproducible_output_test.cpp)
# The glTF2 folder of the same package, as bare scenes; the outcome of every file is printed.
celray_test(corpus_gltf_test SOURCES corpus_gltf_test.cpp)
target_compile_definitions(corpus_gltf_test PRIVATE CELRAY_ASSIMP_MODELS="${CELRAY_ASSIMP_MODELS}")
# Hostile images: huge claimed sizes, truncated textures, a FIFO or device as a ramp; both back ends.
celray_test(hostile_image_test SOURCES hostile_image_test.cpp)
# Inputs whose memory once grew far past the scene's need (peak resident set measured).
celray_test(memory_bounds_test SOURCES memory_bounds_test.cpp)
