# A check of the documentation check: a tree with one problem of each kind (a long README, a
# missing file, a missing image, an anchor no heading has, an anchor on a file that is not Markdown,
# a merge's conflict markers)
# beside links that are right (a heading with code and punctuation, a link inside a code block,
# text with semicolons and brackets) must report exactly the problems.
#
#   cmake -DCHECK=<check_docs.cmake> -DWORK=<scratch folder> -P check_docs_test.cmake
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/toon/a ${WORK}/scenes)
file(WRITE ${WORK}/CMakeLists.txt "# a file that is not Markdown\n")
set(readme "# Title\n\n[fine](toon/a/README.md#celray-bench-the-table), [missing](nope.md)\n")
foreach(i RANGE 1 248)
  string(APPEND readme "line ${i}\n")
endforeach()
file(WRITE ${WORK}/README.md "${readme}")
file(WRITE ${WORK}/toon/a/README.md
"# A layer
## `celray bench`: the (table)
Text with a [bracket; and] semicolons; [self](#celray-bench-the-table), [top](../../README.md#title).
[bad anchor](../../README.md#nothing) and ![picture](../../scenes/x.png)
```sh
echo [inside](inside.md)
```
[not markdown](../../CMakeLists.txt#L1) [web](https://example.com/x.md)
")
file(WRITE ${WORK}/scenes/README.md "# Scenes\n<<<<<<< HEAD\nours\n=======\ntheirs\n>>>>>>> branch\n")
execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${WORK} -P ${CHECK} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(rc EQUAL 0)
  message(FATAL_ERROR "the check passed a tree with problems:\n${out}")
endif()
foreach(expected
    "README.md: 251 lines, more than 250"
    "README.md: nope.md: no such file"
    "toon/a/README.md: ../../README.md#nothing: no heading with that anchor"
    "toon/a/README.md: ../../scenes/x.png: no such file"
    "toon/a/README.md: ../../CMakeLists.txt#L1: an anchor on a file that is not Markdown"
    "scenes/README.md: holds a merge's conflict markers"
    "6 documentation problems in 3 files")
  string(FIND "${out}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected \"${expected}\" in:\n${out}")
  endif()
endforeach()
message("the check reports every kind of documentation problem, and only those")
