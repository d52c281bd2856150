# ctest cases of the orient_points example: they run the built tool on a
# sampled sphere (written by test/tool/make_sphere.cpp) and compare what it
# wrote with what it was given (test/tool/check_outputs.cpp). Its command line
# is unit-tested by test/tool/test_tool_options.cpp, which has every error of
# the option parser; the cases here keep a few of them, as a process.
#
# Included from test/CMakeLists.txt:
#   include(${PROJECT_SOURCE_DIR}/examples/orient_points_tests.cmake)
# registers the cases. The same file run as `cmake -DCASE=... -P` runs one
# case (see the script part below).

if(NOT CMAKE_SCRIPT_MODE_FILE)
  find_package(PNG REQUIRED)
  add_executable(orient_points_make_sphere ${CMAKE_CURRENT_LIST_DIR}/../test/tool/make_sphere.cpp)
  target_link_libraries(orient_points_make_sphere PRIVATE CGAL::CGAL)
  add_executable(orient_points_check ${CMAKE_CURRENT_LIST_DIR}/../test/tool/check_outputs.cpp)
  target_link_libraries(orient_points_check PRIVATE CGAL::CGAL PNG::PNG)
  add_executable(test_tool_options ${CMAKE_CURRENT_LIST_DIR}/../test/tool/test_tool_options.cpp)
  target_include_directories(test_tool_options PRIVATE ${CMAKE_CURRENT_LIST_DIR})
  target_link_libraries(test_tool_options PRIVATE CGAL::Orient_by_contraction_visibility GTest::gtest_main)
  # NO_PRETTY_VALUES: the cases are named by their rows, not by the bytes of their parameters.
  gtest_discover_tests(test_tool_options TEST_PREFIX orient_points.options. NO_PRETTY_VALUES DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS orient_points)

  set(_orient_points_cases
    # Each output format keeps the points, their order and unit normals.
    format_ply_binary format_ply_ascii format_xyz format_pwn
    # Each input format.
    input_ply input_off input_pwn
    # What OUTPUT keeps of INPUT: PLY properties, an .xyz file's colours and extra columns.
    ply_properties_kept xyz_colours_are_not_normals xyz_extra_column
    # Normals and methods.
    # Thinning.
    remove_outliers simplify
    normals_pca normal_neighbors_auto normals_input normals_input_drop non_finite_points method_mst method_mst_each_piece method_none
    # The orienter's parameters.
    confidence viewpoints_6 viewpoints_26 viewpoints_file sensor_properties scan_index_property weights normal_offset
    solved_points
    # Poisson and picture.
    reconstruct_off reconstruct_ply reconstruct_obj trim_open_surface failed_reconstruction_keeps_output render render_back_facing
    render_unoriented_grey render_up_guessed
    # stderr.
    summary quiet quiet_keeps_unoriented_note help
    # Errors: exit status 1, one error line on stderr (after the lines of the stages that ended), nothing written.
    # Of the command line: a few, the others are in test_tool_options.
    error_no_arguments error_unknown_option error_output_extension error_mesh_extension error_picture_extension
    # Of the files and the points.
    error_missing_input error_input_is_folder error_empty_input error_garbage_xyz error_garbage_ply error_truncated_ply
    error_ply_property_before_element error_ply_mixed_coordinate_types error_input_extension error_output_folder_missing
    error_thinning_leaves_too_few error_viewpoints_file_missing error_viewpoints_file_garbage error_viewpoints_file_empty
    error_sensor_properties_missing error_scan_index_property_missing error_scan_index_out_of_range
    error_scan_index_not_whole
    error_normals_input_without_normals error_normals_input_colours error_confidence_of_another_type error_same_target
    error_output_is_input error_output_is_input_by_another_path error_mesh_is_input
    error_too_few_points_for_jet error_too_few_points_to_reconstruct error_points_all_equal
    error_points_on_a_line error_coplanar_reconstruct)

  include(${CMAKE_CURRENT_LIST_DIR}/../test/tool/script_test.cmake)
  foreach(_case IN LISTS _orient_points_cases)
    add_script_test(orient_points.${_case}
      DEFINE CASE=${_case} TOOL=$<TARGET_FILE:orient_points> MAKE_SPHERE=$<TARGET_FILE:orient_points_make_sphere>
             CHECK=$<TARGET_FILE:orient_points_check> WORK=${CMAKE_CURRENT_BINARY_DIR}/orient_points_tests/${_case}
      PROPERTIES TIMEOUT 300 LABELS orient_points)
  endforeach()
  return()
endif()

# ---------------------------------------------------------------------------
# Script mode: one case. CASE, TOOL, MAKE_SPHERE, CHECK and WORK are given.

cmake_minimum_required(VERSION 3.16)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

# Runs a program, fails the case when its exit status is not 0.
function(run_ok)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\nstdout: ${out}\nstderr: ${err}")
  endif()
  message(STATUS "${out}")
endfunction()

# Makes a test sphere: sphere(FILE COUNT [make_sphere options]).
function(sphere file count)
  run_ok("${MAKE_SPHERE}" "${WORK}/${file}" ${count} ${ARGN})
endfunction()

# Runs the tool with ARGN; sets rc, out, err in the caller.
macro(run_tool)
  execute_process(COMMAND "${TOOL}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "orient_points ${ARGN}\nexit status: ${rc}\nstderr:\n${err}")
endmacro()

# The tool must succeed; then CHECK is run with the given arguments.
function(tool_then_check)
  cmake_parse_arguments(T "" "" "TOOL_ARGS;CHECK_ARGS" ${ARGN})
  run_tool(${T_TOOL_ARGS})
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "orient_points failed with status ${rc}: ${err}")
  endif()
  if(T_CHECK_ARGS)
    run_ok("${CHECK}" ${T_CHECK_ARGS})
  endif()
  set(err "${err}" PARENT_SCOPE)
  set(out "${out}" PARENT_SCOPE)
endfunction()

function(expect_file_starts_with file text)
  file(READ "${file}" head LIMIT 200)
  string(FIND "${head}" "${text}" at)
  if(NOT at EQUAL 0)
    message(FATAL_ERROR "${file} does not start with '${text}':\n${head}")
  endif()
endfunction()

function(expect_no_temporaries)
  file(GLOB leftovers "${WORK}/.*.tmp-*")
  if(leftovers)
    message(FATAL_ERROR "temporary files left behind: ${leftovers}")
  endif()
endfunction()

# The bumpy 40 x 40 floor and roof (z 0, 0.25 or 0.5 over a unit grid, 10
# apart) of the room cases: sets `points` to the lines "x y z COLUMNS" and
# `reference` to the lines "x y z NORMAL", floor first. In FLOOR_COLUMNS,
# @QUARTER@ is the point's quarter of the floor, 0-3.
function(room floor_columns roof_columns floor_normal roof_normal)
  set(points "")
  set(reference "")
  foreach(sheet 0 1)
    foreach(x RANGE 39)
      foreach(y RANGE 39)
        math(EXPR bump "(${x} * 7 + ${y} * 3) % 3 * 25")
        if(sheet EQUAL 0)
          math(EXPR quarter "${x} / 20 + ${y} / 20 * 2")
          string(REPLACE "@QUARTER@" "${quarter}" columns "${floor_columns}")
          string(APPEND points "${x} ${y} 0.${bump} ${columns}\n")
          string(APPEND reference "${x} ${y} 0.${bump} ${floor_normal}\n")
        else()
          string(APPEND points "${x} ${y} 10.${bump} ${roof_columns}\n")
          string(APPEND reference "${x} ${y} 10.${bump} ${roof_normal}\n")
        endif()
      endforeach()
    endforeach()
  endforeach()
  set(points "${points}" PARENT_SCOPE)
  set(reference "${reference}" PARENT_SCOPE)
endfunction()

set(sentinel "not written by orient_points\n")
set(OUT "${WORK}/out.ply")
set(MESH "${WORK}/mesh.off")
set(PIC "${WORK}/picture.png")

# ---- cases that must succeed ----------------------------------------------
if(CASE MATCHES "^format_")
  sphere(sphere.xyz 1500)
  string(REGEX REPLACE "^format_" "" format "${CASE}")
  set(ascii)
  if(format STREQUAL "ply_ascii")
    set(ascii --ascii)
  endif()
  string(REGEX REPLACE "_.*" "" ext "${format}")
  set(target "${WORK}/out.${ext}")
  file(WRITE "${target}" "${sentinel}") # an existing target is replaced
  tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${target}" ${ascii}
                  CHECK_ARGS points "${WORK}/sphere.xyz" "${target}")
  if(format STREQUAL "ply_binary")
    expect_file_starts_with("${target}" "ply\nformat binary_little_endian 1.0\n")
  elseif(format STREQUAL "ply_ascii")
    expect_file_starts_with("${target}" "ply\nformat ascii 1.0\n")
  else()
    file(STRINGS "${target}" lines)
    list(LENGTH lines count)
    list(GET lines 0 first)
    string(REGEX MATCHALL "[^ ]+" fields "${first}")
    list(LENGTH fields field_count)
    if(NOT count EQUAL 1500 OR NOT field_count EQUAL 6)
      message(FATAL_ERROR "${target}: ${count} lines (expected 1500), first '${first}' (expected x y z nx ny nz)")
    endif()
  endif()
  expect_no_temporaries()

elseif(CASE MATCHES "^input_")
  string(REGEX REPLACE "^input_" "" ext "${CASE}")
  set(options)
  if(ext STREQUAL "pwn")
    set(options --normals random)
  endif()
  sphere(sphere.${ext} 1500 ${options})
  tool_then_check(TOOL_ARGS "${WORK}/sphere.${ext}" -o "${WORK}/out.xyz"
                  CHECK_ARGS points "${WORK}/sphere.${ext}" "${WORK}/out.xyz")

elseif(CASE STREQUAL "ply_properties_kept")
  # Colours and a label, in order and type, beside the normals and the votes; a text OUTPUT says what it leaves out.
  sphere(sphere.ply 1500 --colours --label)
  tool_then_check(TOOL_ARGS "${WORK}/sphere.ply" -o "${OUT}" --confidence
                  CHECK_ARGS properties "${WORK}/sphere.ply" "${OUT}")
  run_ok("${CHECK}" points "${WORK}/sphere.ply" "${OUT}" --confidence)
  file(READ "${OUT}" head LIMIT 400)
  if(NOT head MATCHES "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty int label\nproperty double nx\nproperty double ny\nproperty double nz\nproperty int confidence\n")
    message(FATAL_ERROR "the PLY header does not list INPUT's properties, then the normals and votes:\n${head}")
  endif()
  if(NOT err MATCHES "and INPUT's properties red, green, blue, label")
    message(FATAL_ERROR "stderr does not name the properties kept:\n${err}")
  endif()
  tool_then_check(TOOL_ARGS "${WORK}/sphere.ply" -o "${WORK}/out.xyz")
  if(NOT err MATCHES "a PLY OUTPUT would keep INPUT's red, green, blue, label")
    message(FATAL_ERROR "stderr does not say what a text OUTPUT leaves out:\n${err}")
  endif()

elseif(CASE STREQUAL "xyz_colours_are_not_normals")
  # "x y z r g b": CGAL's reader would take the colours for normals. They are read as colours, kept in a PLY OUTPUT.
  sphere(sphere.xyz 1500 --colours)
  sphere(reference.ply 1500 --colours)
  tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${OUT}"
                  CHECK_ARGS properties "${WORK}/reference.ply" "${OUT}")
  run_ok("${CHECK}" points "${WORK}/reference.ply" "${OUT}")
  if(NOT err MATCHES "points without normals" OR NOT err MATCHES "note: INPUT's columns 4-6 are colours")
    message(FATAL_ERROR "stderr does not say the columns are colours:\n${err}")
  endif()

elseif(CASE STREQUAL "xyz_extra_column")
  # "x y z label": CGAL's reader refuses 4 columns ("incomplete normal coordinates"); the 4th is kept as column_4.
  sphere(sphere.xyz 1500 --label)
  tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${OUT}" --ascii)
  file(READ "${OUT}" head LIMIT 400)
  if(NOT head MATCHES "property double column_4\n" OR NOT err MATCHES "4 columns: x y z and column_4, not normals")
    message(FATAL_ERROR "column_4 is not in OUTPUT, or stderr does not say so:\n${head}\n${err}")
  endif()
  sphere(reference.ply 1500)
  run_ok("${CHECK}" points "${WORK}/reference.ply" "${OUT}")
  # A first line with the point count, as CGAL's reader allows.
  file(READ "${WORK}/sphere.xyz" points)
  file(WRITE "${WORK}/counted.xyz" "1500 4\n${points}")
  tool_then_check(TOOL_ARGS "${WORK}/counted.xyz" -o "${OUT}"
                  CHECK_ARGS points "${WORK}/reference.ply" "${OUT}")
  # "x y z nx ny nz label": CGAL's reader drops the 7th column; it is kept as column_7, the normals read.
  sphere(normals_and_label.xyz 1500 --normals outward --label)
  tool_then_check(TOOL_ARGS "${WORK}/normals_and_label.xyz" -o "${OUT}" --ascii --normals input --method none
                  CHECK_ARGS points "${WORK}/reference.ply" "${OUT}")
  file(READ "${OUT}" head LIMIT 400)
  if(NOT head MATCHES "property double nz\nproperty double column_7\n" OR NOT err MATCHES "7 columns: x y z, normals and column_7")
    message(FATAL_ERROR "column_7 is not in OUTPUT after the normals, or stderr does not say so:\n${head}\n${err}")
  endif()

elseif(CASE STREQUAL "remove_outliers")
  # 20 points far from the sphere are left out; the sphere's points are all kept, in order.
  sphere(sphere.xyz 1500)
  file(READ "${WORK}/sphere.xyz" points)
  foreach(i RANGE 1 20)
    math(EXPR x "${i} * 3 - 30")
    string(APPEND points "${x} 12 -9\n")
  endforeach()
  file(WRITE "${WORK}/with_outliers.xyz" "${points}")
  tool_then_check(TOOL_ARGS "${WORK}/with_outliers.xyz" -o "${OUT}" --remove-outliers 2
                  CHECK_ARGS points "${WORK}/sphere.xyz" "${OUT}" --subset)
  if(NOT err MATCHES "thin +[0-9.]+ s +20 outliers removed \\(root mean square distance to 24 neighbours above 2 x [^\n]*: 1500 points left")
    message(FATAL_ERROR "stderr does not report the 20 outliers removed:\n${err}")
  endif()

elseif(CASE STREQUAL "simplify")
  sphere(sphere.xyz 3000)
  tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${OUT}" --simplify 2 --confidence
                  CHECK_ARGS points "${WORK}/sphere.xyz" "${OUT}" --subset --confidence --min-voted 0.3)
  string(REGEX MATCH "removed by the grid of cell [^\n]*: ([0-9]+) points left" line "${err}")
  if(NOT line OR CMAKE_MATCH_1 LESS 300 OR CMAKE_MATCH_1 GREATER 2000)
    message(FATAL_ERROR "stderr does not report a thinned set (300 to 2000 of 3000 points):\n${err}")
  endif()

elseif(CASE STREQUAL "normals_pca")
  sphere(sphere.xyz 1500)
  tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${OUT}" --normals pca --normal-neighbors 12
                  CHECK_ARGS points "${WORK}/sphere.xyz" "${OUT}")

elseif(CASE STREQUAL "normal_neighbors_auto")
  # By default the neighbours of the normals follow CGAL's scale estimate,
  # within 18-30: 18 on a clean sphere, 30 on one whose points are moved up
  # to 10 % of its radius (the sphere with outward normals as reference).
  sphere(sphere.xyz 1500)
  tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${OUT}" CHECK_ARGS points "${WORK}/sphere.xyz" "${OUT}")
  if(NOT err MATCHES "jet fitting, 18 neighbours \\(auto\\)")
    message(FATAL_ERROR "a clean sphere did not get 18 neighbours by default:\n${err}")
  endif()
  sphere(noisy.xyz 3000 --noise 0.1)
  sphere(reference.xyz 3000 --noise 0.1 --normals outward)
  tool_then_check(TOOL_ARGS "${WORK}/noisy.xyz" -o "${OUT}" CHECK_ARGS normals "${WORK}/reference.xyz" "${OUT}" 0.999)
  if(NOT err MATCHES "jet fitting, 30 neighbours \\(auto\\)")
    message(FATAL_ERROR "a noisy sphere did not get 30 neighbours by default:\n${err}")
  endif()
  tool_then_check(TOOL_ARGS "${WORK}/noisy.xyz" -o "${OUT}" --normal-neighbors 24)
  if(NOT err MATCHES "jet fitting, 24 neighbours\n")
    message(FATAL_ERROR "--normal-neighbors 24 was not used:\n${err}")
  endif()

elseif(CASE STREQUAL "normals_input" OR CASE STREQUAL "normals_input_drop")
  # Random signs, and every 37th normal 0 0 0: those stay in place with a
  # zero normal, or are left out with --drop-unoriented; stderr says so.
  sphere(sphere.xyz 1500 --normals random --zero-normal-every 37)
  if(CASE STREQUAL "normals_input")
    tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${OUT}" --normals input --confidence
                    CHECK_ARGS points "${WORK}/sphere.xyz" "${OUT}" --confidence)
  else()
    tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${OUT}" --normals input --drop-unoriented
                    CHECK_ARGS points "${WORK}/sphere.xyz" "${OUT}" --dropped)
  endif()
  if(NOT err MATCHES "40 unoriented" OR NOT err MATCHES "40 points could not be oriented \\(40 with a zero or non-finite normal\\)")
    message(FATAL_ERROR "stderr does not report the 40 unoriented points:\n${err}")
  endif()

elseif(CASE STREQUAL "non_finite_points")
  # Binary PLY with NaN coordinates for every 50th point: written back in
  # place (NaN coordinates, zero normal), never passed to the orienter.
  sphere(sphere.ply 1500 --normals random --nan-every 50)
  tool_then_check(TOOL_ARGS "${WORK}/sphere.ply" -o "${OUT}" --normals input --render "${PIC}"
                  CHECK_ARGS points "${WORK}/sphere.ply" "${OUT}")
  if(NOT err MATCHES "30 with non-finite coordinates" OR NOT err MATCHES "30 unoriented" OR
     NOT err MATCHES "30 points could not be oriented \\(30 with non-finite coordinates\\)")
    message(FATAL_ERROR "stderr does not report the 30 non-finite points:\n${err}")
  endif()

elseif(CASE STREQUAL "method_mst")
  sphere(sphere.xyz 1500)
  tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${OUT}" --method mst --mst-neighbors 12
                  CHECK_ARGS points "${WORK}/sphere.xyz" "${OUT}")
  if(NOT err MATCHES "mst, 12 neighbours")
    message(FATAL_ERROR "stderr does not name the method:\n${err}")
  endif()

elseif(CASE STREQUAL "method_mst_each_piece")
  # With 3 neighbours the tree's graph falls apart: mst_orient_normals alone orients 6 of the
  # 1500 points; each piece gets its own tree (any side: the check asks for unit normals only).
  sphere(sphere.xyz 1500)
  tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${OUT}" --method mst --mst-neighbors 3
                  CHECK_ARGS points "${WORK}/sphere.xyz" "${OUT}" --min-outward 0)
  if(NOT err MATCHES "pieces \\(each its own tree\\): 1500 oriented, 0 unoriented")
    message(FATAL_ERROR "stderr does not report the pieces and every point oriented:\n${err}")
  endif()

elseif(CASE STREQUAL "method_none")
  # Inward normals kept as they are: the check fails unless all point inwards.
  sphere(sphere.xyz 1500 --normals inward)
  tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${OUT}" --normals input --method none
                  CHECK_ARGS points "${WORK}/sphere.xyz" "${OUT}" --inward --min-outward 1)

elseif(CASE STREQUAL "confidence")
  sphere(sphere.xyz 1500)
  tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${OUT}" --confidence
                  CHECK_ARGS points "${WORK}/sphere.xyz" "${OUT}" --confidence)
  file(READ "${OUT}" head LIMIT 400)
  if(NOT head MATCHES "property int confidence\n")
    message(FATAL_ERROR "no 'property int confidence' in the PLY header:\n${head}")
  endif()

elseif(CASE STREQUAL "viewpoints_6" OR CASE STREQUAL "viewpoints_26")
  string(REGEX REPLACE "^viewpoints_" "" count "${CASE}")
  sphere(sphere.xyz 1500)
  # Fewer viewpoints see fewer points: 6 give a vote to about a third.
  tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${OUT}" --viewpoints ${count} --confidence
                  CHECK_ARGS points "${WORK}/sphere.xyz" "${OUT}" --confidence --min-voted 0.2)
  if(NOT err MATCHES "${count} viewpoints")
    message(FATAL_ERROR "stderr does not report ${count} viewpoints:\n${err}")
  endif()

elseif(CASE STREQUAL "viewpoints_file")
  sphere(sphere.xyz 1500)
  # Scanner positions in the sphere's coordinates (centre 0.3 -0.2 0.5, radius 1.5).
  file(WRITE "${WORK}/views.xyz" "# 8 scanners around the sphere\n4 4 4\n4 4 -4\n4 -4 4\n4 -4 -4\n\n-4 4 4\n-4 4 -4\n-4 -4 4\n-4 -4 -4\n")
  tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${OUT}" --viewpoints-file "${WORK}/views.xyz"
                  CHECK_ARGS points "${WORK}/sphere.xyz" "${OUT}")
  if(NOT err MATCHES "8 scanner positions")
    message(FATAL_ERROR "stderr does not report 8 scanner positions:\n${err}")
  endif()

elseif(CASE STREQUAL "sensor_properties")
  # The room's floor scanned from 100 above, its ceiling from 100 below, each
  # point's scanner in its float properties sx sy sz. No single position turns
  # the floor up and the ceiling down; each point's does (reference.xyz).
  room("20 20 100" "20 20 -100" "0 0 1" "0 0 -1")
  file(WRITE "${WORK}/room.ply" "ply\nformat ascii 1.0\nelement vertex 3200\nproperty float x\nproperty float y\n"
             "property float z\nproperty float sx\nproperty float sy\nproperty float sz\nend_header\n${points}")
  file(WRITE "${WORK}/reference.xyz" "${reference}")
  tool_then_check(TOOL_ARGS "${WORK}/room.ply" -o "${OUT}" --sensor-properties sx,sy,sz
                  CHECK_ARGS normals "${WORK}/reference.xyz" "${OUT}" 0.99)
  if(NOT err MATCHES "the scanner of each point from sx, sy, sz")
    message(FATAL_ERROR "stderr does not report the scanner of each point:\n${err}")
  endif()
  # Thinning renumbers the points: each keeps its own scanner.
  tool_then_check(TOOL_ARGS "${WORK}/room.ply" -o "${WORK}/thinned.ply" --sensor-properties sx,sy,sz --simplify 2
                  CHECK_ARGS normals "${WORK}/reference.xyz" "${WORK}/thinned.ply" 0.99 --subset)
  if(NOT err MATCHES "thin .* 1060 points left")
    message(FATAL_ERROR "--simplify 2 did not thin the sheets to 1060 points:\n${err}")
  endif()
  # Without them both sheets come out on the same side: half of the points against the reference.
  tool_then_check(TOOL_ARGS "${WORK}/room.ply" -o "${WORK}/no_scanners.ply")
  execute_process(COMMAND "${CHECK}" normals "${WORK}/reference.xyz" "${WORK}/no_scanners.ply" 0.9
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0)
    message(FATAL_ERROR "the sheets came out as their scanners see them without the scanners:\n${out}${err}")
  endif()

elseif(CASE STREQUAL "scan_index_property")
  # The room's floor scanned from four stations inside, scans 0-3 by quarter,
  # its roof from above, scan 4. The four inside stations also see the roof
  # from below, so the positions alone turn it down; numbered by its scan, each
  # point faces its own station and the roof comes out up (reference.xyz). A
  # PLY uchar property, or an .xyz file's fourth column.
  room("@QUARTER@" "4" "0 0 1" "0 0 1")
  file(WRITE "${WORK}/room.ply" "ply\nformat ascii 1.0\nelement vertex 3200\nproperty float x\nproperty float y\n"
             "property float z\nproperty uchar scan\nend_header\n${points}")
  file(WRITE "${WORK}/room.xyz" "${points}")
  file(WRITE "${WORK}/scanners.xyz" "# scans 0-3 inside, 4 above the roof\n10 10 5\n30 10 5\n10 30 5\n30 30 5\n20 20 60\n")
  file(WRITE "${WORK}/reference.xyz" "${reference}")
  tool_then_check(TOOL_ARGS "${WORK}/room.ply" -o "${OUT}" --viewpoints-file "${WORK}/scanners.xyz"
                            --scan-index-property scan
                  CHECK_ARGS normals "${WORK}/reference.xyz" "${OUT}" 0.99)
  if(NOT err MATCHES "5 scanner positions, the scanner of each point numbered by scan")
    message(FATAL_ERROR "stderr does not report the scanner of each point:\n${err}")
  endif()
  tool_then_check(TOOL_ARGS "${WORK}/room.xyz" -o "${WORK}/from_xyz.ply" --viewpoints-file "${WORK}/scanners.xyz"
                            --scan-index-property column_4 --simplify 2
                  CHECK_ARGS normals "${WORK}/reference.xyz" "${WORK}/from_xyz.ply" 0.99 --subset)
  tool_then_check(TOOL_ARGS "${WORK}/room.ply" -o "${WORK}/positions_only.ply" --viewpoints-file "${WORK}/scanners.xyz")
  execute_process(COMMAND "${CHECK}" normals "${WORK}/reference.xyz" "${WORK}/positions_only.ply" 0.9
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0)
    message(FATAL_ERROR "the roof came out up from the positions alone:\n${out}${err}")
  endif()

elseif(CASE STREQUAL "solved_points")
  sphere(sphere.xyz 3000)
  tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${OUT}" --solved-points 800
                  CHECK_ARGS points "${WORK}/sphere.xyz" "${OUT}" --min-outward 0.99)
elseif(CASE STREQUAL "normal_offset")
  sphere(sphere.xyz 3000)
  tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${OUT}" --normal-offset 0.25
                  CHECK_ARGS points "${WORK}/sphere.xyz" "${OUT}" --min-outward 0.99)
elseif(CASE STREQUAL "weights")
  sphere(sphere.xyz 1500)
  tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${OUT}" --neighbors 12 --attraction-weight 3
                            --contraction-weight 0.5 --hpr-exponent 2 --confidence-scales 1
                  CHECK_ARGS points "${WORK}/sphere.xyz" "${OUT}" --min-outward 0.95)

elseif(CASE MATCHES "^reconstruct_")
  string(REGEX REPLACE "^reconstruct_" "" ext "${CASE}")
  sphere(sphere.xyz 3000)
  tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${OUT}" --reconstruct "${WORK}/mesh.${ext}"
                  CHECK_ARGS mesh "${WORK}/mesh.${ext}" --min-faces 200)
  expect_no_temporaries()

elseif(CASE STREQUAL "trim_open_surface")
  # Poisson closes a hemisphere by a balloon; trimming leaves the part near the points, open. --trim 0 keeps the balloon.
  sphere(half.xyz 3000 --hemisphere)
  tool_then_check(TOOL_ARGS "${WORK}/half.xyz" -o "${OUT}" --reconstruct "${MESH}" --mesh-resolution 0.3
                  CHECK_ARGS mesh "${MESH}" --open --min-faces 300)
  if(NOT err MATCHES "reconstruct +[0-9.]+ s [^\n]* faces, [1-9][0-9]* removed farther than 3 S from the points")
    message(FATAL_ERROR "stderr does not report the faces trimmed:\n${err}")
  endif()
  tool_then_check(TOOL_ARGS "${WORK}/half.xyz" -o "${OUT}" --reconstruct "${MESH}" --mesh-resolution 0.3 --trim 0
                  CHECK_ARGS mesh "${MESH}" --any-shape --min-faces 300)
  if(NOT err MATCHES "faces, untrimmed;")
    message(FATAL_ERROR "stderr does not say the surface is untrimmed:\n${err}")
  endif()

elseif(CASE STREQUAL "failed_reconstruction_keeps_output")
  # Half the normals are 0 0 0: 8 oriented points are too few for Poisson. That is found after OUTPUT
  # was written: OUTPUT and the picture are kept, the error line says so, no MESH is created.
  sphere(sphere.xyz 16 --normals outward --zero-normal-every 2)
  run_tool("${WORK}/sphere.xyz" -o "${OUT}" --normals input --method none --render "${PIC}" --reconstruct "${MESH}")
  if(NOT rc EQUAL 1 OR NOT err MATCHES "(^|\n)write +[0-9.]+ s [^\n]*\nrender +[0-9.]+ s [^\n]*\norient_points: error: Poisson reconstruction needs at least 10 points, the set of oriented points has 8 \\(OUTPUT '[^']*out.ply', PICTURE '[^']*picture.png' written\\)\n$")
    message(FATAL_ERROR "expected exit status 1, the stage lines and an error line naming the files kept; got ${rc}:\n${err}")
  endif()
  run_ok("${CHECK}" points "${WORK}/sphere.xyz" "${OUT}")
  if(EXISTS "${MESH}" OR NOT EXISTS "${PIC}")
    message(FATAL_ERROR "MESH created or PICTURE missing")
  endif()
  expect_no_temporaries()

elseif(CASE STREQUAL "render")
  sphere(sphere.xyz 3000)
  tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${OUT}" --render "${PIC}" --size 320x240
                  CHECK_ARGS png "${PIC}" 320 240 --min-front 0.95 --max-back 0.03)
  run_ok("${CHECK}" png "${PIC}" 320 240 --min-front 0.95 --max-back 0.03)
  # From below, and a second size: still all front-facing.
  tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${OUT}" --render "${PIC}" --size 100x150 --view 0,-1,0.2
                  CHECK_ARGS png "${PIC}" 100 150 --min-front 0.95 --max-back 0.03)

elseif(CASE STREQUAL "render_back_facing")
  # Inward normals kept (--method none) must show black.
  sphere(sphere.xyz 3000 --normals inward)
  tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${OUT}" --normals input --method none --render "${PIC}"
                            --size 200x200
                  CHECK_ARGS png "${PIC}" 200 200 --min-back 0.9 --max-front 0.05)

elseif(CASE STREQUAL "render_unoriented_grey")
  # A third of the normals are 0 0 0: those points are drawn, in grey, and the caption counts them.
  sphere(sphere.xyz 3000 --normals outward --zero-normal-every 3)
  tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${OUT}" --normals input --method none --render "${PIC}"
                            --size 200x200
                  CHECK_ARGS png "${PIC}" 200 200 --min-grey 0.1 --max-grey 0.6 --max-back 0.03)
  if(NOT err MATCHES "% away from it, [1-4][0-9]\\.[0-9] % an unoriented point")
    message(FATAL_ERROR "the render line does not count the unoriented points:\n${err}")
  endif()

elseif(CASE STREQUAL "render_up_guessed")
  # A flat slab (z spread 0.2, x and y 2): z is shown upwards; --up overrides it.
  set(slab "")
  foreach(i RANGE 0 29)
    foreach(j RANGE 0 29)
      math(EXPR k "(${i} * 7 + ${j} * 3) % 5")
      string(APPEND slab "0.${i}${j} 1.${j}${i} 0.0${k}\n")
    endforeach()
  endforeach()
  file(WRITE "${WORK}/slab.xyz" "${slab}")
  tool_then_check(TOOL_ARGS "${WORK}/slab.xyz" -o "${OUT}" --render "${PIC}" --size 100x100)
  if(NOT err MATCHES "up 0,0,1;")
    message(FATAL_ERROR "the render line does not show z upwards for a flat slab:\n${err}")
  endif()
  tool_then_check(TOOL_ARGS "${WORK}/slab.xyz" -o "${OUT}" --render "${PIC}" --size 100x100 --up 1,0,0)
  if(NOT err MATCHES "up 1,0,0;")
    message(FATAL_ERROR "--up was not used:\n${err}")
  endif()
  sphere(sphere.xyz 1500)
  tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${OUT}" --render "${PIC}" --size 100x100)
  if(NOT err MATCHES "up 0,1,0;")
    message(FATAL_ERROR "the render line does not show y upwards for a sphere:\n${err}")
  endif()

elseif(CASE STREQUAL "summary")
  sphere(sphere.xyz 1500)
  tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${OUT}" --reconstruct "${MESH}" --render "${PIC}")
  foreach(stage read normals orient write render reconstruct)
    if(NOT err MATCHES "(^|\n)${stage} +[0-9]+\\.[0-9][0-9] s ")
      message(FATAL_ERROR "no summary line with a time for the stage '${stage}':\n${err}")
    endif()
  endforeach()
  if(NOT err MATCHES "1500 oriented, 0 unoriented")
    message(FATAL_ERROR "no count of unoriented points:\n${err}")
  endif()

elseif(CASE STREQUAL "quiet")
  sphere(sphere.xyz 1500)
  tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${OUT}" --quiet --render "${PIC}"
                  CHECK_ARGS points "${WORK}/sphere.xyz" "${OUT}")
  if(NOT err STREQUAL "" OR NOT out STREQUAL "")
    message(FATAL_ERROR "--quiet printed something:\nstdout: ${out}\nstderr: ${err}")
  endif()

elseif(CASE STREQUAL "quiet_keeps_unoriented_note")
  # Points left unoriented are data the user must hear about, even with --quiet: one line.
  sphere(sphere.xyz 1500 --normals outward --zero-normal-every 100)
  tool_then_check(TOOL_ARGS "${WORK}/sphere.xyz" -o "${OUT}" --normals input --quiet
                  CHECK_ARGS points "${WORK}/sphere.xyz" "${OUT}")
  if(NOT err MATCHES "^note: 15 points could not be oriented [^\n]*\n$" OR NOT out STREQUAL "")
    message(FATAL_ERROR "--quiet did not print exactly the note on the 15 unoriented points:\nstdout: ${out}\nstderr: ${err}")
  endif()

elseif(CASE STREQUAL "help")
  run_tool(--help)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "--help exited with ${rc}")
  endif()
  foreach(option -o --ascii --confidence --drop-unoriented --reconstruct --mesh-resolution --trim --render --size --view --up --quiet --remove-outliers --simplify
                 --normals --normal-neighbors --method --neighbors --viewpoints --viewpoints-file --sensor-properties
                 --scan-index-property
                 --hpr-exponent --normal-offset --attraction-weight --contraction-weight --confidence-scales
                 --mst-neighbors --help)
    string(FIND "${out}" "  ${option} " at)
    if(at EQUAL -1)
      string(FIND "${out}" " ${option}," at)
    endif()
    if(at EQUAL -1)
      string(FIND "${out}" ", ${option} " at)
    endif()
    if(at EQUAL -1)
      message(FATAL_ERROR "--help does not list ${option}:\n${out}")
    endif()
  endforeach()
  if(NOT out MATCHES "default 10" OR NOT out MATCHES "default 18")
    message(FATAL_ERROR "--help does not give the defaults:\n${out}")
  endif()

# ---- cases that must fail: orient_points_error_tests.cmake --------------
elseif(CASE MATCHES "^error_")
  include(${CMAKE_CURRENT_LIST_DIR}/orient_points_error_tests.cmake)

else()
  message(FATAL_ERROR "unknown case ${CASE}")
endif()
