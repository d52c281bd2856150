# Benchmark of orient_by_contraction_visibility against mst_orient_normals and Open3D:
# build/bin/orientation_benchmark [--quick] [--large] [--data DIR] [--output DIR].
# Its parts are the headers of benchmark/benchmark; its results are Markdown filled into the
# templates of benchmark/templates, read at run time from the sources (BENCHMARK_TEMPLATE_DIR).
# Open3D's column needs an interpreter that imports open3d (Debian: python3-open3d); its
# pictures are rendered by orient_points.
set(OPEN3D_PYTHON /usr/bin/python3 CACHE FILEPATH "Python that imports open3d, for the benchmark's Open3D column")
add_executable(orientation_benchmark orientation_benchmark.cpp)
target_link_libraries(orientation_benchmark PRIVATE CGAL::Orient_by_contraction_visibility)
target_include_directories(orientation_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/test/support)
target_compile_definitions(orientation_benchmark PRIVATE
  CGAL_DATA_DIR="${CGAL_DATA_DIR}"
  BENCHMARK_OUTPUT_DIR="${PROJECT_SOURCE_DIR}/doc"
  BENCHMARK_CASES_DIR="${CMAKE_BINARY_DIR}/benchmark_cases"
  ORIENT_POINTS="$<TARGET_FILE:orient_points>"
  OPEN3D_PYTHON="${OPEN3D_PYTHON}"
  OPEN3D_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/open3d_orient.py"
  BENCHMARK_TEMPLATE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/templates")
add_dependencies(orientation_benchmark orient_points)

# Accuracy for one parameter setting beside mst_orient_normals (doc/tuning.md).
add_executable(parameter_sweep parameter_sweep.cpp)
target_link_libraries(parameter_sweep PRIVATE CGAL::Orient_by_contraction_visibility)
target_include_directories(parameter_sweep PRIVATE ${PROJECT_SOURCE_DIR}/test/support)
target_compile_definitions(parameter_sweep PRIVATE CGAL_DATA_DIR="${CGAL_DATA_DIR}")

# The method's stages as point files, for the manual's figures.
add_executable(method_stages method_stages.cpp)
target_link_libraries(method_stages PRIVATE CGAL::Orient_by_contraction_visibility)
target_include_directories(method_stages PRIVATE ${PROJECT_SOURCE_DIR}/test/support)
target_compile_definitions(method_stages PRIVATE CGAL_DATA_DIR="${CGAL_DATA_DIR}")
