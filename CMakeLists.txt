cmake_minimum_required(VERSION 3.16)
project(CGAL_Orient_by_contraction_visibility VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Every program (examples, tools, tests, benchmarks) lands in build/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Sanitized builds (scripts/test.sh makes one): every report is fatal, none suppressed.
option(ORIENT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(ORIENT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# The libFuzzer target (test/fuzz), with clang.
option(ORIENT_FUZZ "Build the libFuzzer target fuzz_orient_points_input (needs clang)" OFF)

# CGAL's config declares BUILD_TESTING OFF before include(CTest) would: say ON first.
option(BUILD_TESTING "Build the tests" ON)
find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
find_package(TBB QUIET)
include(CGAL_TBB_support)

# The package itself: header-only, an INTERFACE target users link.
add_library(orient_by_contraction_visibility INTERFACE)
add_library(CGAL::Orient_by_contraction_visibility ALIAS orient_by_contraction_visibility)
target_include_directories(orient_by_contraction_visibility INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(orient_by_contraction_visibility INTERFACE CGAL::CGAL CGAL::Eigen3_support)
if(TARGET CGAL::TBB_support)
  target_link_libraries(orient_by_contraction_visibility INTERFACE CGAL::TBB_support)
else()
  message(STATUS "TBB not found: Parallel_tag falls back to sequential code")
endif()

# CGAL's data package (Debian's libcgal-demo) gives the meshes and scans that
# tests, examples and benchmarks run on.
include(cmake/CGAL_data.cmake)

include(CTest)
add_subdirectory(examples)
if(BUILD_TESTING)
  add_subdirectory(test)
endif()
add_subdirectory(benchmark)

# Install rules: headers plus a find_package-able config.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/CGAL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS orient_by_contraction_visibility EXPORT Orient_by_contraction_visibilityTargets)
install(EXPORT Orient_by_contraction_visibilityTargets
  NAMESPACE CGAL::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Orient_by_contraction_visibility)
configure_package_config_file(cmake/Orient_by_contraction_visibilityConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Orient_by_contraction_visibilityConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Orient_by_contraction_visibility)
write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/Orient_by_contraction_visibilityConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/Orient_by_contraction_visibilityConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/Orient_by_contraction_visibilityConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Orient_by_contraction_visibility)
