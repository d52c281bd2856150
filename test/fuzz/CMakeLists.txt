# The fuzz target of orient_points' reader followed by the orienter
# (fuzz_orient_points_input.cpp says what counts as a bug).
#
# fuzz_replay, any compiler: runs the seed corpus and the inputs that once
# crashed (regressions/), as a ctest.
# fuzz_orient_points_input, clang with -DORIENT_FUZZ=ON: the libFuzzer binary
# (scripts/test.sh runs it for a bounded time).
set(_fuzz_sources fuzz_orient_points_input.cpp)

add_executable(fuzz_replay ${_fuzz_sources} replay_main.cpp)
target_include_directories(fuzz_replay PRIVATE ${PROJECT_SOURCE_DIR}/examples)
target_link_libraries(fuzz_replay PRIVATE CGAL::Orient_by_contraction_visibility)
add_test(NAME fuzz_replay
  COMMAND fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
set_tests_properties(fuzz_replay PROPERTIES LABELS orienter)

if(ORIENT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ORIENT_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_executable(fuzz_orient_points_input ${_fuzz_sources})
  target_include_directories(fuzz_orient_points_input PRIVATE ${PROJECT_SOURCE_DIR}/examples)
  target_link_libraries(fuzz_orient_points_input PRIVATE CGAL::Orient_by_contraction_visibility)
  target_compile_options(fuzz_orient_points_input PRIVATE -fsanitize=fuzzer,address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(fuzz_orient_points_input PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
