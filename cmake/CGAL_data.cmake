# Finds the data of CGAL's demo package (Debian: libcgal-demo installs
# /usr/share/doc/libcgal-dev/data.tar.gz) and unpacks its meshes and point sets
# into the build tree once. Sets CGAL_DATA_DIR to the folder that holds
# meshes/ and points_3/, or leaves it empty when the package is missing.
set(CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
    "CGAL's data archive (Debian package libcgal-demo)")
set(CGAL_DATA_DIR "")
if(EXISTS "${CGAL_DATA_ARCHIVE}")
  set(_unpacked "${CMAKE_BINARY_DIR}/cgal_data")
  if(NOT EXISTS "${_unpacked}/data/meshes/bunny00.off")
    message(STATUS "Unpacking CGAL data from ${CGAL_DATA_ARCHIVE}")
    file(ARCHIVE_EXTRACT INPUT "${CGAL_DATA_ARCHIVE}" DESTINATION "${_unpacked}"
         PATTERNS "data/meshes/*" "data/points_3/*")
  endif()
  set(CGAL_DATA_DIR "${_unpacked}/data")
else()
  message(WARNING "CGAL data archive not found (${CGAL_DATA_ARCHIVE}); install libcgal-demo")
endif()
