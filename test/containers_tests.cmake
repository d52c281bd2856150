# Tests that the orienter takes any point container, and that forgetting the
# normal map is a readable compile-time error.
#
# Included from test/CMakeLists.txt:
#   include(${CMAKE_CURRENT_SOURCE_DIR}/containers_tests.cmake)
# registers the tests. The same file run as `cmake -DBUILD_TARGET=... -P` builds
# one compile-fail target (see the script part below).

if(NOT CMAKE_SCRIPT_MODE_FILE)
  set(_test_dir ${CMAKE_CURRENT_LIST_DIR})

  # Every container and kernel gives the same orientations (GoogleTest).
  add_executable(test_containers ${_test_dir}/test_containers.cpp)
  target_include_directories(test_containers PRIVATE ${_test_dir}/support)
  target_compile_definitions(test_containers PRIVATE CGAL_DATA_DIR="${CGAL_DATA_DIR}")
  target_link_libraries(test_containers PRIVATE CGAL::Orient_by_contraction_visibility GTest::gtest_main)
  gtest_discover_tests(test_containers DISCOVERY_TIMEOUT 60)

  # A call without normal_map must stop at the static_assert with its
  # message. The targets are built by ctest only (EXCLUDE_FROM_ALL): the
  # first must fail with the message, the second (the same call with a
  # normal map) must build, so the failure is known to come from the missing
  # map alone. (PASS_REGULAREXPRESSION does not ignore the exit status with
  # CMake 3.25, hence the script.)
  add_executable(compile_fail_missing_normal_map EXCLUDE_FROM_ALL ${_test_dir}/compile_fail/missing_normal_map.cpp)
  target_link_libraries(compile_fail_missing_normal_map PRIVATE CGAL::Orient_by_contraction_visibility)
  add_executable(compile_fail_with_normal_map EXCLUDE_FROM_ALL ${_test_dir}/compile_fail/missing_normal_map.cpp)
  target_compile_definitions(compile_fail_with_normal_map PRIVATE WITH_NORMAL_MAP)
  target_link_libraries(compile_fail_with_normal_map PRIVATE CGAL::Orient_by_contraction_visibility)
  include(${_test_dir}/tool/script_test.cmake)
  foreach(_case missing_normal_map with_normal_map)
    # One build at a time in the build folder, whatever ctest -j says.
    add_script_test(compile_fail.${_case}
      DEFINE BUILD_DIR=${CMAKE_BINARY_DIR} CONFIG=$<CONFIG> BUILD_TARGET=compile_fail_${_case}
      PROPERTIES TIMEOUT 600 LABELS compile_fail RESOURCE_LOCK build_folder)
  endforeach()
  return()
endif()

# ---------------------------------------------------------------------------
# Script mode: builds BUILD_TARGET in BUILD_DIR.
execute_process(COMMAND ${CMAKE_COMMAND} --build "${BUILD_DIR}" --target "${BUILD_TARGET}" --config "${CONFIG}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "build ${BUILD_TARGET}: exit status ${rc}\n${out}${err}")
if(BUILD_TARGET STREQUAL "compile_fail_missing_normal_map")
  if(rc EQUAL 0)
    message(FATAL_ERROR "a call without normal_map compiled")
  endif()
  if(NOT "${out}${err}" MATCHES "orient_by_contraction_visibility needs a normal_map named parameter")
    message(FATAL_ERROR "the compiler's output does not say 'needs a normal_map'")
  endif()
  # Readable: the static_assert is the only error.
  string(REGEX MATCHALL "error: " errors "${out}${err}")
  list(LENGTH errors count)
  if(NOT count EQUAL 1)
    message(FATAL_ERROR "${count} compiler errors, expected the static_assert alone")
  endif()
elseif(NOT rc EQUAL 0)
  message(FATAL_ERROR "the same call with a normal_map does not compile")
endif()
