# ctest cases of the *_example programs: each runs an example in a folder of
# its own, checks its exit status and the counts it prints, then checks the
# file it wrote with test/tool/check_example_output.cpp.
#
# Included from test/CMakeLists.txt:
#   include(${PROJECT_SOURCE_DIR}/examples/examples_tests.cmake)
# registers the cases. The same file run as `cmake -DCASE=... -P` runs one
# case (see the script part below).

if(NOT CMAKE_SCRIPT_MODE_FILE)
  add_executable(examples_check ${CMAKE_CURRENT_LIST_DIR}/../test/tool/check_example_output.cpp)
  target_link_libraries(examples_check PRIVATE CGAL::CGAL)

  # CASE names are <example>.<case>.
  set(_example_cases custom_property_maps_example.default)
  if(CGAL_DATA_DIR)
    list(APPEND _example_cases
      orient_normals_example.default orient_normals_example.kitten orient_normals_example.missing_input
      orient_point_set_3_example.default orient_point_set_3_example.kitten
      orient_and_reconstruct_example.default orient_and_reconstruct_example.sphere
      compare_with_mst_example.default compare_with_mst_example.sphere
      orient_scan_from_scanner_example.default orient_scan_from_scanner_example.below
      orient_scan_from_scanner_example.bad_position)
  else()
    message(STATUS "CGAL data not found: only custom_property_maps_example is tested")
  endif()

  include(${CMAKE_CURRENT_LIST_DIR}/../test/tool/script_test.cmake)
  foreach(_case IN LISTS _example_cases)
    string(REGEX REPLACE "\\..*" "" _example "${_case}")
    add_script_test(examples.${_case}
      DEFINE CASE=${_case} EXAMPLE=$<TARGET_FILE:${_example}> CHECK=$<TARGET_FILE:examples_check>
             DATA=${CGAL_DATA_DIR}/points_3 WORK=${CMAKE_CURRENT_BINARY_DIR}/examples_tests/${_case}
      PROPERTIES TIMEOUT 300 LABELS examples)
  endforeach()
  return()
endif()

# ---------------------------------------------------------------------------
# Script mode: one case. CASE, EXAMPLE, CHECK, DATA and WORK are given.

cmake_minimum_required(VERSION 3.16)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

# Runs the example with ARGN in WORK; sets rc, out, err in the caller.
macro(run_example)
  execute_process(COMMAND "${EXAMPLE}" ${ARGN} WORKING_DIRECTORY "${WORK}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${EXAMPLE} ${ARGN}\nexit status: ${rc}\nstdout:\n${out}stderr:\n${err}")
endmacro()

# The example must succeed and print every regular expression of ARGN.
macro(example_ok)
  cmake_parse_arguments(E "" "" "ARGS;EXPECT" ${ARGN})
  run_example(${E_ARGS})
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the example failed with status ${rc}")
  endif()
  foreach(regex IN LISTS E_EXPECT)
    if(NOT out MATCHES "${regex}")
      message(FATAL_ERROR "stdout does not match '${regex}'")
    endif()
  endforeach()
endmacro()

# Runs the checker; fails the case when it fails.
function(check)
  execute_process(COMMAND "${CHECK}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "check ${ARGN}: ${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "check failed: ${out}${err}")
  endif()
endfunction()

set(sphere "${DATA}/sphere_1k.xyz") # 1050 points
set(kitten "${DATA}/kitten.xyz")    # 5210 points
set(b9 "${DATA}/b9_training.ply")   # 22300 points, airborne LIDAR

if(CASE STREQUAL "orient_normals_example.default")
  # No argument: CGAL::data_file_path("points_3/sphere_1k.xyz"), written to
  # oriented_normals.ply in the working folder.
  example_ok(EXPECT "Read 1050 points\n" "1050 points oriented, 0 unoriented\n" "Wrote oriented_normals.ply\n")
  check(points "${WORK}/oriented_normals.ply" 1050 --min-outward 0.999)

elseif(CASE STREQUAL "orient_normals_example.kitten")
  example_ok(ARGS "${kitten}" "${WORK}/kitten.ply" EXPECT "Read 5210 points\n" "5210 points oriented, 0 unoriented\n")
  # The kitten is not star-shaped: correctly oriented, 90.6 % of its normals
  # point away from the centre of its bounding box; 1 % of flips falls below.
  check(points "${WORK}/kitten.ply" 5210 --min-outward 0.895)

elseif(CASE STREQUAL "orient_normals_example.missing_input")
  run_example("${WORK}/nothing.xyz" "${WORK}/out.ply")
  if(rc EQUAL 0 OR NOT err MATCHES "Error: cannot read file" OR EXISTS "${WORK}/out.ply")
    message(FATAL_ERROR "expected a failure with 'Error: cannot read file' and no output")
  endif()

elseif(CASE MATCHES "^orient_point_set_3_example\\.")
  if(CASE MATCHES "default$")
    set(args)
    set(count 1050)
    set(file "${WORK}/oriented_point_set.ply")
    set(min_outward 0.999)
  else()
    set(args "${kitten}" "${WORK}/kitten.ply")
    set(count 5210)
    set(file "${WORK}/kitten.ply")
    set(min_outward 0.895)
  endif()
  example_ok(ARGS ${args} EXPECT "0 points could not be oriented\n" "${count} points oriented, [0-9]+ with a non-zero vote\n")
  string(REGEX MATCH "([0-9]+) with a non-zero vote" _ "${out}")
  set(voted ${CMAKE_MATCH_1})
  # About half the points or more are seen with only one of P and S.
  math(EXPR at_least "${count} * 3 / 10")
  if(voted LESS at_least)
    message(FATAL_ERROR "only ${voted} of ${count} points have a non-zero vote")
  endif()
  check(points "${file}" ${count} --min-outward ${min_outward} --confidence ${voted})

elseif(CASE MATCHES "^orient_and_reconstruct_example\\.")
  if(CASE MATCHES "default$")
    set(args)
    set(points "${kitten}")
    set(count 5210)
    set(mesh "${WORK}/reconstructed.off")
  else()
    set(args "${sphere}" "${WORK}/sphere.ply")
    set(points "${sphere}")
    set(count 1050)
    set(mesh "${WORK}/sphere.ply")
  endif()
  example_ok(ARGS ${args} EXPECT "${count} points oriented\n" "Reconstructed a mesh of [0-9]+ vertices and [0-9]+ faces\n")
  string(REGEX MATCH "and ([0-9]+) faces" _ "${out}")
  set(faces ${CMAKE_MATCH_1})
  if(faces LESS 150)
    message(FATAL_ERROR "a mesh of ${faces} faces only")
  endif()
  check(mesh "${mesh}" "${points}" --faces ${faces} --max-distance 0.05)

elseif(CASE MATCHES "^compare_with_mst_example\\.")
  if(CASE MATCHES "default$")
    set(args)
    set(count 5210)
  else()
    set(args "${sphere}")
    set(count 1050)
  endif()
  set(time "[0-9]+(\\.[0-9]+)?(e-?[0-9]+)? s\n")
  example_ok(ARGS ${args}
             EXPECT "orient_by_contraction_visibility: ${count} oriented in ${time}"
                    "mst_orient_normals: +${count} oriented in ${time}"
                    "The orienters disagree on [0-9]+ of ${count} points\n")
  # On these clean closed scans both orient every normal outwards.
  string(REGEX MATCH "disagree on ([0-9]+) of" _ "${out}")
  math(EXPR at_most "${count} / 100")
  if(CMAKE_MATCH_1 GREATER at_most)
    message(FATAL_ERROR "the orienters disagree on ${CMAKE_MATCH_1} points, more than 1 %")
  endif()

elseif(CASE STREQUAL "orient_scan_from_scanner_example.default")
  # CGAL::data_file_path("points_3/b9_training.ply"), the scanner above it:
  # 99.21 % of the normals come out up (walls and a few trees aside).
  example_ok(EXPECT "Read 22300 points\n" "Scanner at 596694 243676 170.255\n" "22300 points oriented, 0 unoriented\n"
                    "Wrote oriented_scan.ply\n")
  string(REGEX MATCH "([0-9]+) of 22300 normals point up" _ "${out}")
  if(NOT CMAKE_MATCH_1 OR CMAKE_MATCH_1 LESS 21631)
    message(FATAL_ERROR "'${CMAKE_MATCH_1}' of 22300 normals up, fewer than 97 %")
  endif()
  check(points "${WORK}/oriented_scan.ply" 22300 --min-up 0.97)

elseif(CASE STREQUAL "orient_scan_from_scanner_example.below")
  # The scanner's position is read in the scan's coordinates: 73 m below the
  # ground it turns the scan down (2.87 % of the normals up).
  example_ok(ARGS "${b9}" "${WORK}/below.ply" 596694 243676 0 EXPECT "Scanner at 596694 243676 0\n")
  string(REGEX MATCH "([0-9]+) of 22300 normals point up" _ "${out}")
  if(NOT CMAKE_MATCH_1 OR CMAKE_MATCH_1 GREATER 2230)
    message(FATAL_ERROR "'${CMAKE_MATCH_1}' of 22300 normals up with the scanner below, more than 10 %")
  endif()

elseif(CASE STREQUAL "orient_scan_from_scanner_example.bad_position")
  # A word, an empty argument, NaN and infinity are not positions.
  # (execute_process itself: run_example's list of arguments would drop the empty one)
  foreach(bad "north" "" "nan" "inf")
    execute_process(COMMAND "${EXAMPLE}" "${b9}" "${WORK}/out.ply" 596694 "${bad}" 0 WORKING_DIRECTORY "${WORK}"
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(rc EQUAL 0 OR NOT err MATCHES "^Error: the scanner position must be three finite numbers\n$"
       OR EXISTS "${WORK}/out.ply")
      message(FATAL_ERROR "'${bad}' as a coordinate: expected a failure naming the scanner position and no output")
    endif()
  endforeach()
  # A scan 1 cm wide: a finite position 1e308 away cannot be mapped to the
  # package's normalized frame, and the library's exception becomes one line.
  set(grid "")
  foreach(x RANGE 5)
    foreach(y RANGE 4)
      string(APPEND grid "0.00${x} 0.00${y} 0.000${x}\n")
    endforeach()
  endforeach()
  file(WRITE "${WORK}/small.xyz" "${grid}")
  run_example("${WORK}/small.xyz" "${WORK}/out.ply" 1e308 1e308 1e308)
  if(rc EQUAL 0 OR NOT err MATCHES "^Error: orient_by_contraction_visibility: a viewpoint is too far from the points\n$"
     OR EXISTS "${WORK}/out.ply")
    message(FATAL_ERROR "a scanner too far away: expected the library's one-line error and no output")
  endif()

elseif(CASE STREQUAL "custom_property_maps_example.default")
  example_ok(EXPECT "0 samples could not be oriented\n" "[0-9]+ of 2000 normals point outwards\n")
  string(REGEX MATCH "([0-9]+) of 2000 normals" _ "${out}")
  if(CMAKE_MATCH_1 LESS 1990)
    message(FATAL_ERROR "only ${CMAKE_MATCH_1} of 2000 normals point outwards")
  endif()

else()
  message(FATAL_ERROR "unknown case ${CASE}")
endif()
