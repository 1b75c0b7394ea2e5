# Install into a scratch prefix, then build and run the examples against it as an outside project.
add_test(NAME Package.InstalledExamplesBuildAndRun
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work -DCXX=${CMAKE_CXX_COMPILER}
                 -DPYTHON=$<IF:$<BOOL:${CELRAY_BUILD_PYTHON}>,${Python3_EXECUTABLE},> -DPYTHON_DIR=${CELRAY_PYTHON_INSTALL_DIR}
                 -DLIBDIR=${CMAKE_INSTALL_LIBDIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
set_tests_properties(Package.InstalledExamplesBuildAndRun PROPERTIES TIMEOUT 600)
add_test(NAME Package.ReadmeProgramIsAnExample
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_program_test.cmake)
# The public API's shape: every public header in <celray/celray.hpp> and the library's README, and no
# name parser or error convention but celray::Error in them; and a check of the check.
add_test(NAME Package.PublicHeadersAreListedAndThrowError
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_public_headers.cmake)
add_test(NAME Package.PublicHeaderCheckReportsEachProblem
         COMMAND ${CMAKE_COMMAND} -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/check_public_headers.cmake
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/public_headers_tree -P ${CMAKE_CURRENT_SOURCE_DIR}/check_public_headers_test.cmake)
