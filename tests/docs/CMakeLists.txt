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
