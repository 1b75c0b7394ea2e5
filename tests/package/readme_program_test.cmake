# The README's program is examples/readme.cpp byte for byte, so the README cannot show code that
# does not compile: the first ```cpp block after "A whole program" must equal the file.
#
#   cmake -DSOURCE=<source tree> -P readme_program_test.cmake
cmake_minimum_required(VERSION 3.25)
file(READ ${SOURCE}/README.md readme)
file(READ ${SOURCE}/examples/readme.cpp program)
string(FIND "${readme}" "A whole program" at)
if(at EQUAL -1)
  message(FATAL_ERROR "README.md has no \"A whole program\" paragraph")
endif()
string(SUBSTRING "${readme}" ${at} -1 rest)
string(FIND "${rest}" "```cpp\n" open)
if(open EQUAL -1)
  message(FATAL_ERROR "README.md: no ```cpp block after \"A whole program\"")
endif()
math(EXPR open "${open} + 7")
string(SUBSTRING "${rest}" ${open} -1 rest)
string(FIND "${rest}" "```" close)
string(SUBSTRING "${rest}" 0 ${close} block)
if(NOT block STREQUAL program)
  message(FATAL_ERROR "README.md's program differs from examples/readme.cpp:\n--- README ---\n${block}--- examples/readme.cpp ---\n${program}")
endif()
message("README program = examples/readme.cpp")
