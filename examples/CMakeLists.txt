# Example programs, each built from <name>.cpp to build/bin/<name>.
# To add one, append its name to this list.
set(examples
  orient_points
  orient_normals_example
  orient_point_set_3_example
  orient_and_reconstruct_example
  compare_with_mst_example
  custom_property_maps_example
  orient_scan_from_scanner_example
)

foreach(example IN LISTS examples)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE CGAL::Orient_by_contraction_visibility)
endforeach()

# The *_example programs read CGAL::data_file_path("points_3/...") by default,
# as CGAL's own examples do: the compile definition gives the unpacked data
# folder (the environment variable CGAL_DATA_DIR overrides it at run time).
foreach(example IN LISTS examples)
  if(example MATCHES "_example$")
    target_compile_definitions(${example} PRIVATE CGAL_DATA_DIR="${CGAL_DATA_DIR}")
  endif()
endforeach()

# orient_points --render writes PNG pictures with libpng (Debian: libpng-dev).
find_package(PNG REQUIRED)
target_link_libraries(orient_points PRIVATE PNG::PNG)
