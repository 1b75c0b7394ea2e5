# The include check over the source tree, and a check of the check on a tree with one wrong include
# of each kind.
add_test(NAME Layers.IncludesPointDown
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
add_test(NAME Layers.TheCheckReportsEveryKindOfWrongInclude
         COMMAND ${CMAKE_COMMAND} -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/wrong_tree -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_test.cmake)
