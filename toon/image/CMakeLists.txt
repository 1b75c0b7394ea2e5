# Framebuffers and image files. OpenImageIO appears in this folder only.
celray_library(celray_image image.cpp image_file.cpp image_library_version.cpp png_bytes.cpp texture_sampler.cpp texture_image.cpp)
target_link_libraries(celray_image PUBLIC celray_shading PRIVATE celray_oiio)
