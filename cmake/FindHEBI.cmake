# Finds HEBI's C API (hebi.h + libhebi.so.2, major version 2), as HEBI ships it in its C++ API and
# ROS packages: <root>/include/hebi.h and <root>/lib/linux_x86_64/libhebi.so* (or <root>/lib/).
# The root comes from HEBI_ROOT (CMake variable or environment) or CMAKE_PREFIX_PATH.
#
# Defines HEBI_FOUND, HEBI_INCLUDE_DIR, HEBI_LIBRARY (the real file) and the imported target
# HEBI::hebi. The library is linked through a link named by its SONAME (libhebi.so.2) in the build
# tree: a copy of HEBI's folder that lost its symbolic links (libhebi.so.2 as a one-line text file)
# still builds and runs.
if(NOT HEBI_ROOT AND DEFINED ENV{HEBI_ROOT})
  set(HEBI_ROOT "$ENV{HEBI_ROOT}" CACHE PATH "HEBI's C API folder (include/hebi.h, lib/linux_x86_64/)")
endif()
set(_hebi_roots)
if(HEBI_ROOT)
  list(APPEND _hebi_roots "${HEBI_ROOT}")
endif()
list(APPEND _hebi_roots ${CMAKE_PREFIX_PATH})

find_path(HEBI_INCLUDE_DIR hebi.h PATHS ${_hebi_roots} PATH_SUFFIXES include NO_DEFAULT_PATH)
find_path(HEBI_INCLUDE_DIR hebi.h)

# The library: the first candidate that is an ELF file, not a link's stand-in.
foreach(_root IN LISTS _hebi_roots)
  if(HEBI_LIBRARY)
    break()
  endif()
  file(GLOB _candidates "${_root}/lib/linux_x86_64/libhebi.so*" "${_root}/lib/libhebi.so*")
  list(SORT _candidates)
  list(REVERSE _candidates)  # libhebi.so.2.0 before libhebi.so.2 before libhebi.so
  foreach(_candidate IN LISTS _candidates)
    file(READ "${_candidate}" _magic LIMIT 4 HEX)
    if(_magic STREQUAL "7f454c46")
      get_filename_component(_real "${_candidate}" REALPATH)
      set(HEBI_LIBRARY "${_real}" CACHE FILEPATH "HEBI's C API library (an ELF file)")
      break()
    endif()
  endforeach()
endforeach()

if(HEBI_INCLUDE_DIR AND EXISTS "${HEBI_INCLUDE_DIR}/hebi.h")
  file(STRINGS "${HEBI_INCLUDE_DIR}/hebi.h" _hebi_version_fn REGEX "hebiGetLibraryVersion")
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(HEBI REQUIRED_VARS HEBI_LIBRARY HEBI_INCLUDE_DIR _hebi_version_fn)

if(HEBI_FOUND AND NOT TARGET HEBI::hebi)
  set(_link_dir "${CMAKE_BINARY_DIR}/hebi_lib")
  file(MAKE_DIRECTORY "${_link_dir}")
  file(CREATE_LINK "${HEBI_LIBRARY}" "${_link_dir}/libhebi.so.2" SYMBOLIC)
  add_library(HEBI::hebi SHARED IMPORTED)
  set_target_properties(HEBI::hebi PROPERTIES
    IMPORTED_LOCATION "${_link_dir}/libhebi.so.2"
    IMPORTED_SONAME libhebi.so.2
    INTERFACE_INCLUDE_DIRECTORIES "${HEBI_INCLUDE_DIR}")
endif()
