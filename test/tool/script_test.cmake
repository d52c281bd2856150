# SPDX-License-Identifier: GPL-3.0-or-later
# add_script_test(<name> DEFINE <variable>=<value>... PROPERTIES <property> <value>...)
# registers the ctest case <name> that runs the calling file as a script,
# `cmake -D<variable>=<value>... -P <file>`, with the test properties given.
# The files of script-driven cases register their cases with it, then run
# one case when cmake runs them with -P.

include_guard(GLOBAL)

function(add_script_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "DEFINE;PROPERTIES")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "add_script_test(${name}): unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  list(TRANSFORM arg_DEFINE PREPEND -D)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${arg_DEFINE} -P ${CMAKE_CURRENT_LIST_FILE})
  if(arg_PROPERTIES)
    set_tests_properties(${name} PROPERTIES ${arg_PROPERTIES})
  endif()
endfunction()
