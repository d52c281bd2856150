find_package(GTest REQUIRED)
include(GoogleTest)

# Tests of the orienter: each stage on its own, the sparse solvers and the
# views' samples, end to end, bad input, properties on random inputs.
foreach(name test_stages test_solvers test_end_to_end test_bad_input test_properties)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${name} PRIVATE CGAL_DATA_DIR="${CGAL_DATA_DIR}")
  target_link_libraries(${name} PRIVATE CGAL::Orient_by_contraction_visibility GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS orienter)
endforeach()

# The memory ceiling per point, at one million points (Release runs only: it
# is not labelled orienter, so the sanitized run leaves it out).
add_executable(test_memory test_memory.cpp)
target_include_directories(test_memory PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(test_memory PRIVATE CGAL::Orient_by_contraction_visibility GTest::gtest_main)
gtest_discover_tests(test_memory DISCOVERY_TIMEOUT 60)

# Arbitrary bytes through orient_points' reader and the orienter.
add_subdirectory(fuzz)

# The test and benchmark support itself.
add_executable(test_ground_truth test_ground_truth.cpp)
target_include_directories(test_ground_truth PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(test_ground_truth PRIVATE CGAL_DATA_DIR="${CGAL_DATA_DIR}")
target_link_libraries(test_ground_truth PRIVATE CGAL::Orient_by_contraction_visibility)
add_test(NAME test_ground_truth COMMAND test_ground_truth)

# The command-line tool orient_points, run on small files.
include(${PROJECT_SOURCE_DIR}/examples/orient_points_tests.cmake)

# The *_example programs, run on small files and their output checked.
include(${PROJECT_SOURCE_DIR}/examples/examples_tests.cmake)
# Any point container and kernel; a missing normal map is a readable compile error.
include(${CMAKE_CURRENT_SOURCE_DIR}/containers_tests.cmake)
