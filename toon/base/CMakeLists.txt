# What every layer shares: the error type, input-file checks, atomic output files and the registry
# of their temporaries, timing.
celray_library(celray_base echoed_input.cpp input_file.cpp atomic_file.cpp atomic_file_set.cpp temporary_registry.cpp paths.cpp)
target_link_libraries(celray_base PUBLIC celray_public_headers)
target_sources(celray_base PRIVATE version.cpp)
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS CELRAY_VERSION="${PROJECT_VERSION}")
