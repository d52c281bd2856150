find_package(GTest REQUIRED)
include(GoogleTest)

# add_orienter_test(<name> [SOURCES <file>...] [INCLUDE_DIRECTORIES <dir>...]
#                   [LABELS <label>] [NO_DATA] [OWN_MAIN [ARGS <arg>...]])
# builds the test program <name> from SOURCES (default: <name>.cpp) with the
# package, INCLUDE_DIRECTORIES (default: test/support) and CGAL_DATA_DIR
# defined (unless NO_DATA), and registers it with ctest, its cases labelled
# LABELS: each GoogleTest case a ctest case (linked with gtest_main), or with
# OWN_MAIN the program one ctest case of its name, run with ARGS. One label
# only: CMake 3.25's gtest_discover_tests cannot give a property a list.
set(_orienter_test_support ${CMAKE_CURRENT_SOURCE_DIR}/support)
function(add_orienter_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "NO_DATA;OWN_MAIN" "LABELS" "SOURCES;INCLUDE_DIRECTORIES;ARGS")
  if(arg_UNPARSED_ARGUMENTS OR (arg_ARGS AND NOT arg_OWN_MAIN))
    message(FATAL_ERROR "add_orienter_test(${name}): unknown arguments (${arg_UNPARSED_ARGUMENTS}) "
                        "or ARGS without OWN_MAIN")
  endif()
  if(NOT arg_SOURCES)
    set(arg_SOURCES ${name}.cpp)
  endif()
  if(NOT arg_INCLUDE_DIRECTORIES)
    set(arg_INCLUDE_DIRECTORIES ${_orienter_test_support})
  endif()
  add_executable(${name} ${arg_SOURCES})
  target_include_directories(${name} PRIVATE ${arg_INCLUDE_DIRECTORIES})
  if(NOT arg_NO_DATA)
    target_compile_definitions(${name} PRIVATE CGAL_DATA_DIR="${CGAL_DATA_DIR}")
  endif()
  target_link_libraries(${name} PRIVATE CGAL::Orient_by_contraction_visibility)
  if(arg_OWN_MAIN)
    add_test(NAME ${name} COMMAND ${name} ${arg_ARGS})
    if(arg_LABELS)
      set_tests_properties(${name} PROPERTIES LABELS ${arg_LABELS})
    endif()
  else()
    target_link_libraries(${name} PRIVATE GTest::gtest_main)
    if(arg_LABELS)
      gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${arg_LABELS})
    else()
      gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
    endif()
  endif()
endfunction()

# Tests of the orienter: each stage on its own (up to the visibility votes,
# those of open scans, then after them, and those that bound large sets), the
# sparse solvers and their preconditioner, end to end, bad input, properties
# on random inputs.
foreach(name test_visibility_stages test_open_scan_stages test_smoothing_stages test_large_set_stages test_solvers
             test_incomplete_cholesky test_end_to_end test_open_scans test_bad_input test_properties)
  add_orienter_test(${name} LABELS orienter)
endforeach()

# The memory ceiling per point, at one million points (Release runs only: it
# is not labelled orienter, so the sanitized run leaves it out).
add_orienter_test(test_memory NO_DATA)

# Arbitrary bytes through orient_points' reader and the orienter.
add_subdirectory(fuzz)

# The test and benchmark support itself.
add_orienter_test(test_ground_truth OWN_MAIN)

# The command-line tool orient_points, run on small files.
include(${PROJECT_SOURCE_DIR}/examples/orient_points_tests.cmake)

# The *_example programs, run on small files and their output checked.
include(${PROJECT_SOURCE_DIR}/examples/examples_tests.cmake)
# Any point container and kernel; a missing normal map is a readable compile error.
include(${CMAKE_CURRENT_SOURCE_DIR}/containers_tests.cmake)
