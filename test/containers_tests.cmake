# Tests that the orienter takes any point container, and that a wrong call
# (no normal map, a parameter of the wrong kind) is a readable compile-time
# error.
#
# Included from test/CMakeLists.txt:
#   include(${CMAKE_CURRENT_SOURCE_DIR}/containers_tests.cmake)
# registers the tests. The same file run as `cmake -DBUILD_TARGET=... -P` builds
# one compile-fail target (see the script part below).

if(NOT CMAKE_SCRIPT_MODE_FILE)
  set(_test_dir ${CMAKE_CURRENT_LIST_DIR})

  # Every container and kernel gives the same orientations (GoogleTest).
  add_orienter_test(test_containers)

  # Calls that must stop at a static_assert with its message (the only
  # error), each beside the same call made right, which must build, so that
  # the failure is known to come from the one mistake. The targets are built
  # by ctest only (EXCLUDE_FROM_ALL). (PASS_REGULAREXPRESSION does not ignore
  # the exit status with CMake 3.25, hence the script.)
  # Rows: case|source in compile_fail/|definition|message (empty: must build).
  set(_compile_cases
    "missing_normal_map|missing_normal_map.cpp||orient_by_contraction_visibility needs a normal_map named parameter"
    "with_normal_map|missing_normal_map.cpp|WITH_NORMAL_MAP|"
    "non_integer_neighbors|parameter_types.cpp|NON_INTEGER_NEIGHBORS|number_of_neighbors is an integer"
    "scalar_viewpoints|parameter_types.cpp|SCALAR_VIEWPOINTS|viewpoints is a range of points"
    "parameter_types_right|parameter_types.cpp||")
  include(${_test_dir}/tool/script_test.cmake)
  foreach(_row IN LISTS _compile_cases)
    string(REPLACE "|" ";" _fields "${_row}")
    list(GET _fields 0 _case)
    list(GET _fields 1 _source)
    list(GET _fields 2 _definition)
    list(GET _fields 3 _message)
    add_executable(compile_fail_${_case} EXCLUDE_FROM_ALL ${_test_dir}/compile_fail/${_source})
    if(_definition)
      target_compile_definitions(compile_fail_${_case} PRIVATE ${_definition})
    endif()
    target_link_libraries(compile_fail_${_case} PRIVATE CGAL::Orient_by_contraction_visibility)
    # One build at a time in the build folder, whatever ctest -j says.
    add_script_test(compile_fail.${_case}
      DEFINE BUILD_DIR=${CMAKE_BINARY_DIR} CONFIG=$<CONFIG> BUILD_TARGET=compile_fail_${_case} "EXPECTED=${_message}"
      PROPERTIES TIMEOUT 600 LABELS compile_fail RESOURCE_LOCK build_folder)
  endforeach()

  # The parameter chain generated from a CGAL list that uses every macro
  # flavour of later CGAL versions.
  add_orienter_test(named_parameter_flavours SOURCES ${_test_dir}/compile/named_parameter_flavours.cpp
    INCLUDE_DIRECTORIES ${_test_dir}/compile NO_DATA OWN_MAIN)
  return()
endif()

# ---------------------------------------------------------------------------
# Script mode: builds BUILD_TARGET in BUILD_DIR; EXPECTED is the message of
# its one compiler error, or empty when it must build.
execute_process(COMMAND ${CMAKE_COMMAND} --build "${BUILD_DIR}" --target "${BUILD_TARGET}" --config "${CONFIG}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "build ${BUILD_TARGET}: exit status ${rc}\n${out}${err}")
if(EXPECTED STREQUAL "")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${BUILD_TARGET}, the call made right, does not compile")
  endif()
  return()
endif()
if(rc EQUAL 0)
  message(FATAL_ERROR "${BUILD_TARGET} compiled: expected the error '${EXPECTED}'")
endif()
if(NOT "${out}${err}" MATCHES "${EXPECTED}")
  message(FATAL_ERROR "the compiler's output does not say '${EXPECTED}'")
endif()
# Readable: the static_assert is the only error.
string(REGEX MATCHALL "error: " errors "${out}${err}")
list(LENGTH errors count)
if(NOT count EQUAL 1)
  message(FATAL_ERROR "${count} compiler errors, expected the static_assert alone")
endif()
