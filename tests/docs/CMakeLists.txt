# The documentation check over the source tree (README.md at most 250 lines, every relative link and
# anchor in the Markdown files resolves), and a check of the check on a tree with one problem of
# each kind.
add_test(NAME Docs.ReadmeIsShortAndEveryLinkResolves
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.cmake)
add_test(NAME Docs.TheCheckReportsEveryKindOfBrokenLink
         COMMAND ${CMAKE_COMMAND} -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/check_docs.cmake
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/broken_tree -P ${CMAKE_CURRENT_SOURCE_DIR}/check_docs_test.cmake)
# The README's one-minute commands, run as written against the built program.
add_test(NAME Docs.ReadmeOneMinuteCommandsRun
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DCELRAY=$<TARGET_FILE:celray>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/one_minute -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands_test.cmake)
set_tests_properties(Docs.ReadmeOneMinuteCommandsRun PROPERTIES TIMEOUT 300)
# The key tables of scenes/README.md are generated from the parameter declaration
# (celray/parameters.hpp): this fails when the checked-in tables differ. To regenerate them:
#   build/tests/docs/schema_tables --write scenes/README.md
add_executable(schema_tables schema_tables.cpp)
target_link_libraries(schema_tables PRIVATE celray_shading celray_base celray_internal celray_warnings)
add_test(NAME Docs.SceneKeyTablesMatchTheParameterDeclaration
         COMMAND schema_tables --check ${PROJECT_SOURCE_DIR}/scenes/README.md)
