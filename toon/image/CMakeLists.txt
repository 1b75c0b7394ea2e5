# Framebuffers and image files. OpenImageIO appears in this folder only, and is linked by one target
# only: the module libcelray_oiio.so, which celray_image opens with dlopen when a run reads or writes
# a format other than PNG (image_library.hpp says why). PNG goes through libspng.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CELRAY_SPNG REQUIRED IMPORTED_TARGET spng)
find_package(ZLIB REQUIRED)

# The module: every file that includes OpenImageIO beyond its version header (oiio_*.cpp).
add_library(celray_oiio_module MODULE oiio_image_library.cpp oiio_texture_image.cpp
    oiio_channel_image.cpp)
set_target_properties(celray_oiio_module PROPERTIES OUTPUT_NAME celray_oiio PREFIX lib
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(celray_oiio_module PRIVATE celray_oiio celray_warnings celray_internal glm::glm)
# The texture functions speak of celray/material.hpp's TextureRef (header-only; no celray code is linked).
target_include_directories(celray_oiio_module PRIVATE ${PROJECT_SOURCE_DIR}/toon/include)
install(TARGETS celray_oiio_module LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

celray_library(celray_image image.cpp image_file.cpp image8_encoding.cpp image_library_loader.cpp image_library_version.cpp png_bytes.cpp
    plane_allocator.cpp texture_sampler.cpp texture_pyramid.cpp toon_ramp.cpp channel_image_file.cpp exr_channel_writer.cpp exr_chunk_codecs.cpp half_rows.cpp image_tile_file.cpp cryptomatte.cpp cryptomatte_coverage.cpp)
target_link_libraries(celray_image PUBLIC celray_shading PRIVATE PkgConfig::CELRAY_SPNG ZLIB::ZLIB TBB::tbb ${CMAKE_DL_LIBS})
# OpenImageIO's version header, for --version without loading the library; nothing here links it.
target_include_directories(celray_image SYSTEM PRIVATE ${OIIO_INCLUDE_DIR})
# Where the loader looks (image_library_loader.cpp): beside the object holding celray_image, the
# library folder as seen from the program folder (bin/../lib), then the build tree's module.
file(RELATIVE_PATH celray_lib_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
target_compile_definitions(celray_image PRIVATE
    CELRAY_IMAGE_MODULE_NAME="libcelray_oiio.so"
    CELRAY_IMAGE_MODULE_FROM_PROGRAM="${celray_lib_from_bin}"
    CELRAY_IMAGE_MODULE_BUILD_PATH="$<TARGET_FILE:celray_oiio_module>")
# Whatever links celray_image can write every format once built: the module is built first.
add_dependencies(celray_image celray_oiio_module)
