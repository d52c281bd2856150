# The fuzz target of orient_points' reader followed by the orienter
# (fuzz_orient_points_input.cpp says what counts as a bug).
#
# fuzz_replay, any compiler: runs the seed corpus and the inputs that once
# crashed (regressions/), as a ctest. Not labelled orienter: under the
# sanitizers these inputs are the fuzz target's first ones (scripts/test.sh).
# fuzz_orient_points_input, clang with -DORIENT_FUZZ=ON: the libFuzzer binary
# (scripts/test.sh runs it for a bounded time).
set(_fuzz_sources fuzz_orient_points_input.cpp)

# (add_orienter_test: test/CMakeLists.txt.)
add_orienter_test(fuzz_replay SOURCES ${_fuzz_sources} replay_main.cpp
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/examples NO_DATA
  OWN_MAIN ARGS ${CMAKE_CURRENT_SOURCE_DIR}/corpus ${CMAKE_CURRENT_SOURCE_DIR}/regressions)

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
