# Example programs, each built from <name>.cpp to build/bin/<name>.
# To add one, append its name to this list.
set(examples
  orient_points
)

foreach(example IN LISTS examples)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE CGAL::Orient_by_contraction_visibility)
endforeach()

# orient_points --render writes PNG pictures with libpng (Debian: libpng-dev).
find_package(PNG REQUIRED)
target_link_libraries(orient_points PRIVATE PNG::PNG)
