# Finds CHOLMOD. SuiteSparse 5 (Debian 12) ships no CMake package: look for
# suitesparse/cholmod.h and libcholmod by hand. SuiteSparse 7 and later
# provide SuiteSparse::CHOLMOD, used when present.
#
# Defines the imported target Cholmod::Cholmod.

find_package(CHOLMOD CONFIG QUIET)
if(TARGET SuiteSparse::CHOLMOD)
  add_library(Cholmod::Cholmod INTERFACE IMPORTED)
  target_link_libraries(Cholmod::Cholmod INTERFACE SuiteSparse::CHOLMOD)
  set(Cholmod_FOUND TRUE)
  return()
endif()

find_path(CHOLMOD_INCLUDE_DIR suitesparse/cholmod.h)
find_library(CHOLMOD_LIBRARY cholmod)
find_library(SUITESPARSE_CONFIG_LIBRARY suitesparseconfig)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Cholmod DEFAULT_MSG CHOLMOD_LIBRARY CHOLMOD_INCLUDE_DIR)

if(Cholmod_FOUND AND NOT TARGET Cholmod::Cholmod)
  add_library(Cholmod::Cholmod UNKNOWN IMPORTED)
  set_target_properties(Cholmod::Cholmod PROPERTIES
    IMPORTED_LOCATION "${CHOLMOD_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${CHOLMOD_INCLUDE_DIR}")
  if(SUITESPARSE_CONFIG_LIBRARY)
    set_property(TARGET Cholmod::Cholmod APPEND PROPERTY INTERFACE_LINK_LIBRARIES "${SUITESPARSE_CONFIG_LIBRARY}")
  endif()
endif()
