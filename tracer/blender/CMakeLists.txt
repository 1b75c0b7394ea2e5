# The Blender render engine add-on (celray_toon/, pure Python on the celray module). The build puts a
# copy in build/tracer/blender/scripts/addons/celray_toon (a Blender scripts folder: tests and
# BLENDER_USER_SCRIPTS use it) and zips it to build/tracer/blender/celray_toon.zip for Blender's
# Preferences > Add-ons > Install; both are installed to share/celray/blender.
file(GLOB celray_addon_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/celray_toon/*.py)
set(addons_dir ${CMAKE_CURRENT_BINARY_DIR}/scripts/addons)
set(addon_dir ${addons_dir}/celray_toon)
set(addon_zip ${CMAKE_CURRENT_BINARY_DIR}/celray_toon.zip)
file(MAKE_DIRECTORY ${addons_dir})

# Where the built add-on looks for the module after its preference and Python's own path: the
# installed copy, then this build's (so the zip works on the machine that built it, installed or not).
set(installed_module_dir "")
set(built_module_dir "")
if(CELRAY_BUILD_PYTHON)
  set(installed_module_dir ${CMAKE_INSTALL_PREFIX}/${CELRAY_PYTHON_INSTALL_DIR})
  set(built_module_dir ${PROJECT_BINARY_DIR}/python)
endif()
configure_file(module_locations.py.in ${CMAKE_CURRENT_BINARY_DIR}/module_locations.py @ONLY)

add_custom_command(
    OUTPUT ${addon_zip}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${addon_dir}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${addon_dir}
    COMMAND ${CMAKE_COMMAND} -E copy ${celray_addon_sources} ${CMAKE_CURRENT_BINARY_DIR}/module_locations.py ${addon_dir}
    COMMAND ${CMAKE_COMMAND} -E tar cf ${addon_zip} --format=zip "--mtime=1980-01-01 00:00:00 UTC" -- celray_toon
    WORKING_DIRECTORY ${addons_dir}
    DEPENDS ${celray_addon_sources} ${CMAKE_CURRENT_BINARY_DIR}/module_locations.py
    COMMENT "Blender add-on celray_toon.zip"
    VERBATIM)
add_custom_target(celray_blender_addon ALL DEPENDS ${addon_zip})

install(FILES ${addon_zip} DESTINATION ${CMAKE_INSTALL_DATADIR}/celray/blender)
install(DIRECTORY ${addon_dir} DESTINATION ${CMAKE_INSTALL_DATADIR}/celray/blender/scripts/addons
        PATTERN __pycache__ EXCLUDE)
