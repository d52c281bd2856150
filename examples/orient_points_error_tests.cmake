# SPDX-License-Identifier: GPL-3.0-or-later
# The orient_points cases that must fail, one per run: exit status 1, one
# error line on stderr (after the lines of the stages that ended), nothing on
# stdout, no file written. Included by orient_points_tests.cmake in script
# mode for a CASE error_<name>, with its helpers and its OUT, MESH, PIC and
# sentinel.

sphere(sphere.xyz 1500)
set(IN "${WORK}/sphere.xyz")
string(REGEX REPLACE "^error_" "" name "${CASE}")
# The files that some cases give.
if(name STREQUAL "empty_input")
  file(WRITE "${WORK}/empty.xyz" "")
elseif(name STREQUAL "garbage_xyz")
  file(WRITE "${WORK}/garbage.xyz" "hello world\nthis is no point set\n")
elseif(name STREQUAL "garbage_ply")
  file(WRITE "${WORK}/garbage.ply" "ply\nformat nonsense 7\nelement vertex 3\nend_header\n%%&&!!")
elseif(name STREQUAL "ply_property_before_element")
  # Found by the fuzzer: CGAL 5.5's reader crashes on this header.
  file(WRITE "${WORK}/no_element.ply" "ply\nformat ascii 1.0\nproperty float x\nelement vertex 1\nend_header\n0\n")
elseif(name STREQUAL "ply_mixed_coordinate_types")
  # Found by the fuzzer: CGAL 5.5's reader crashes on this header too.
  file(WRITE "${WORK}/mixed.ply" "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty uchar y\nproperty float z\nend_header\n0 0 0\n")
elseif(name STREQUAL "truncated_ply")
  sphere(whole.ply 1500 --normals outward --ascii)
  file(READ "${WORK}/whole.ply" whole)
  string(LENGTH "${whole}" length)
  math(EXPR half "${length} / 2")
  string(SUBSTRING "${whole}" 0 ${half} cut)
  file(WRITE "${WORK}/cut.ply" "${cut}")
elseif(name STREQUAL "input_extension")
  file(COPY "${IN}" DESTINATION "${WORK}/copy")
  file(RENAME "${WORK}/copy/sphere.xyz" "${WORK}/sphere.txt")
elseif(name STREQUAL "viewpoints_file_garbage")
  file(WRITE "${WORK}/views.xyz" "1 1 1\n1 one 1\n")
elseif(name STREQUAL "viewpoints_file_empty")
  file(WRITE "${WORK}/views.xyz" "# nothing\n\n")
elseif(name MATCHES "^scan_index")
  file(WRITE "${WORK}/scanners.xyz" "0 0 5\n0 0 -5\n")
  file(WRITE "${WORK}/scans.ply" "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
             "property float z\nproperty int scan\nend_header\n0 0 0 0\n1 0 0 1\n0 1 0 2\n0 0 1 0\n")
  file(WRITE "${WORK}/scans.xyz" "0 0 0 0\n1 0 0 0.5\n0 1 0 1\n0 0 1 1\n")
elseif(name STREQUAL "normals_input_colours")
  sphere(colours.xyz 1500 --colours)
elseif(name STREQUAL "confidence_of_another_type")
  file(WRITE "${WORK}/float_confidence.ply" "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nproperty float confidence\nend_header\n0 0 0 1\n1 0 0 1\n0 1 0 1\n0 0 1 1\n")
elseif(name STREQUAL "mesh_is_input")
  sphere(points.ply 1500)
elseif(name STREQUAL "too_few_points_for_jet")
  file(WRITE "${WORK}/few.xyz" "0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 1 1\n")
elseif(name STREQUAL "too_few_points_to_reconstruct")
  file(WRITE "${WORK}/few.xyz" "0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 1 1\n1 0 1\n0 1 1\n1 1 0\n")
elseif(name STREQUAL "points_all_equal")
  string(REPEAT "1 2 3\n" 100 same)
  file(WRITE "${WORK}/same.xyz" "${same}")
elseif(name STREQUAL "points_on_a_line")
  set(line "")
  foreach(i RANGE 1 100)
    string(APPEND line "${i} 0 0\n")
  endforeach()
  file(WRITE "${WORK}/line.xyz" "${line}")
elseif(name STREQUAL "coplanar_reconstruct")
  set(plane "")
  foreach(i RANGE 1 12)
    foreach(j RANGE 1 12)
      string(APPEND plane "${i} ${j} 0\n")
    endforeach()
  endforeach()
  file(WRITE "${WORK}/plane.xyz" "${plane}")
endif()
# name|arguments|what the error line says. In the arguments, @IN@ is the sphere, @TARGETS@ every target
# (-o @OUT@ --reconstruct @MESH@ --render @PIC@), @WORK@ the case's folder.
set(error_cases
  "no_arguments||missing INPUT"
  "unknown_option|@IN@ @TARGETS@ --frobnicate|unknown option '--frobnicate'"
  "output_extension|@IN@ -o @WORK@/out.txt --render @PIC@|must end in .ply, .xyz or .pwn"
  "mesh_extension|@IN@ -o @OUT@ --reconstruct @WORK@/mesh.stl --render @PIC@|must end in .off, .ply or .obj"
  "picture_extension|@IN@ -o @OUT@ --reconstruct @MESH@ --render @WORK@/picture.jpg|must end in .png"
  "missing_input|@WORK@/nothing.xyz @TARGETS@|No such file"
  "input_is_folder|@WORK@ @TARGETS@|folder"
  "empty_input|@WORK@/empty.xyz @TARGETS@|no point"
  "garbage_xyz|@WORK@/garbage.xyz @TARGETS@|cannot read INPUT"
  "garbage_ply|@WORK@/garbage.ply @TARGETS@|cannot read INPUT"
  "ply_property_before_element|@WORK@/no_element.ply @TARGETS@|a property before any element"
  "ply_mixed_coordinate_types|@WORK@/mixed.ply @TARGETS@|must all be float or all double"
  "truncated_ply|@WORK@/cut.ply @TARGETS@|cannot read INPUT"
  "input_extension|@WORK@/sphere.txt @TARGETS@|must end in .xyz, .pwn, .ply or .off"
  "output_folder_missing|@IN@ -o @WORK@/no/such/folder/out.ply --render @PIC@|cannot write OUTPUT"
  "thinning_leaves_too_few|@IN@ @TARGETS@ --remove-outliers 0.01|--remove-outliers 0.01 left 0 of the 1500 points with finite coordinates, too few to span a surface"
  "viewpoints_file_missing|@IN@ @TARGETS@ --viewpoints-file @WORK@/nothing.xyz|cannot read --viewpoints-file"
  "viewpoints_file_garbage|@IN@ @TARGETS@ --viewpoints-file @WORK@/views.xyz|line 2"
  "viewpoints_file_empty|@IN@ @TARGETS@ --viewpoints-file @WORK@/views.xyz|holds no viewpoint"
  "sensor_properties_missing|@IN@ @TARGETS@ --sensor-properties scanner_x,scanner_y,scanner_z|INPUT '@IN@' has no float or double property 'scanner_x' (--sensor-properties)"
  "scan_index_property_missing|@IN@ @TARGETS@ --viewpoints-file @WORK@/scanners.xyz --scan-index-property scan|INPUT '@IN@' has no property 'scan' (--scan-index-property)"
  "scan_index_out_of_range|@WORK@/scans.ply @TARGETS@ --viewpoints-file @WORK@/scanners.xyz --scan-index-property scan|point 3: scan index 2 ('scan') is not one of the 2 positions of --viewpoints-file (0 to 1)"
  "scan_index_not_whole|@WORK@/scans.xyz @TARGETS@ --viewpoints-file @WORK@/scanners.xyz --scan-index-property column_4|point 2: scan index 0.5 ('column_4')"
  "normals_input_without_normals|@IN@ @TARGETS@ --normals input|has no normals"
  "normals_input_colours|@WORK@/colours.xyz @TARGETS@ --normals input|has no normals (--normals input needs them): its columns 4-6 are colours"
  "confidence_of_another_type|@WORK@/float_confidence.ply -o @OUT@ --confidence|has a property \"confidence\" that is not an int"
  "same_target|@IN@ -o @OUT@ --reconstruct @OUT@ --render @PIC@|is also the OUTPUT"
  # OUTPUT holds the sentinel, which the checks below find untouched.
  "output_is_input|@OUT@ -o @OUT@|OUTPUT '@OUT@' is INPUT"
  "output_is_input_by_another_path|@WORK@/./out.ply -o @OUT@|is INPUT"
  "mesh_is_input|@WORK@/points.ply -o @OUT@ --reconstruct @WORK@/points.ply|MESH '@WORK@/points.ply' is INPUT"
  "too_few_points_for_jet|@WORK@/few.xyz -o @OUT@ --render @PIC@|jet fitting needs 6"
  # Checked as INPUT is read, before any file is written.
  "too_few_points_to_reconstruct|@WORK@/few.xyz @TARGETS@ --normals pca --normal-neighbors 4|needs at least 10 points, INPUT has 8"
  "points_all_equal|@WORK@/same.xyz @TARGETS@|are all equal"
  "points_on_a_line|@WORK@/line.xyz @TARGETS@|are on a line"
  "coplanar_reconstruct|@WORK@/plane.xyz @TARGETS@|coplanar"
)
set(expect "")
foreach(row IN LISTS error_cases)
  string(REPLACE "|" ";" fields "${row}")
  list(GET fields 0 row_name)
  if(row_name STREQUAL name)
    list(GET fields 1 arguments)
    list(GET fields 2 expect)
  endif()
endforeach()
if(expect STREQUAL "")
  message(FATAL_ERROR "unknown case ${CASE}")
endif()
# Split first, then fill in: a path with spaces stays one argument.
separate_arguments(args UNIX_COMMAND "${arguments}")
list(TRANSFORM args REPLACE "^@TARGETS@$" "-o;@OUT@;--reconstruct;@MESH@;--render;@PIC@")
foreach(placeholder IN ITEMS IN OUT MESH PIC WORK)
  list(TRANSFORM args REPLACE "@${placeholder}@" "${${placeholder}}")
  string(REPLACE "@${placeholder}@" "${${placeholder}}" expect "${expect}")
endforeach()

file(WRITE "${OUT}" "${sentinel}")
run_tool(${args})
if(rc EQUAL 0 OR NOT rc MATCHES "^[0-9]+$")
  message(FATAL_ERROR "expected a non-zero exit status, got '${rc}'")
endif()
# One line on stderr says what was wrong, after the summary lines of the stages that ended; nothing on stdout.
set(rest "${err}")
set(stage_lines "^((read|thin|normals|orient|write|render|reconstruct) +[0-9]+\\.[0-9][0-9] s [^\n]*\n)+")
if(rest MATCHES "${stage_lines}")
  string(REGEX REPLACE "${stage_lines}" "" rest "${rest}")
endif()
string(REGEX REPLACE "\n$" "" line "${rest}")
if(line STREQUAL "" OR line MATCHES "\n" OR NOT err MATCHES "\n$")
  message(FATAL_ERROR "expected stage lines and one error line on stderr, got:\n'${err}'")
endif()
if(NOT line MATCHES "^orient_points: error")
  message(FATAL_ERROR "the line does not start with 'orient_points: error': ${line}")
endif()
string(FIND "${line}" "${expect}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the line does not say '${expect}': ${line}")
endif()
if(NOT out STREQUAL "")
  message(FATAL_ERROR "unexpected stdout: ${out}")
endif()
# Nothing created nor overwritten.
file(READ "${OUT}" content)
if(NOT content STREQUAL sentinel)
  message(FATAL_ERROR "${OUT} was overwritten")
endif()
foreach(f "${MESH}" "${PIC}" "${WORK}/out.txt" "${WORK}/out.xyz" "${WORK}/mesh.stl" "${WORK}/picture.jpg")
  if(EXISTS "${f}")
    message(FATAL_ERROR "${f} was created")
  endif()
endforeach()
expect_no_temporaries()
