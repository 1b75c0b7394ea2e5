# Install into a scratch prefix, then build and run the examples against it as an outside project.
add_test(NAME Package.InstalledExamplesBuildAndRun
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work -DCXX=${CMAKE_CXX_COMPILER}
                 -DPYTHON=$<IF:$<BOOL:${CELRAY_BUILD_PYTHON}>,${Python3_EXECUTABLE},> -DPYTHON_DIR=${CELRAY_PYTHON_INSTALL_DIR}
                 -DLIBDIR=${CMAKE_INSTALL_LIBDIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
set_tests_properties(Package.InstalledExamplesBuildAndRun PROPERTIES TIMEOUT 600)
add_test(NAME Package.ReadmeProgramIsAnExample
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_program_test.cmake)
