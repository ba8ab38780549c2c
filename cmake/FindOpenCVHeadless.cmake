# FindOpenCVHeadless: OpenCV's core, imgproc, imgcodecs and videoio libraries without OpenCV's CMake config.
#
# Debian ships OpenCV's CMake config only in libopencv-dev, which pulls in the whole GUI stack. The component
# packages (libopencv-{core,imgproc,imgcodecs,videoio}-dev) hold the headers and libraries alone; this module
# finds them.
#
#   find_package(OpenCVHeadless [VERSION] [REQUIRED] [COMPONENTS core imgproc imgcodecs videoio])
#
# Without COMPONENTS all four are required. A component brings the ones it depends on.
#
# Imported targets: OpenCV::core, OpenCV::imgproc, OpenCV::imgcodecs, OpenCV::videoio (each that was found).
# Result variables: OpenCVHeadless_FOUND, OpenCVHeadless_VERSION, OpenCVHeadless_INCLUDE_DIR,
# OpenCVHeadless_<component>_FOUND, OpenCVHeadless_<component>_LIBRARY.

include(FindPackageHandleStandardArgs)

# What each component links against, in OpenCV's own module graph.
set(_ocvh_deps_core "")
set(_ocvh_deps_imgproc core)
set(_ocvh_deps_imgcodecs imgproc core)
set(_ocvh_deps_videoio imgcodecs imgproc core)
set(_ocvh_known core imgproc imgcodecs videoio)

if(OpenCVHeadless_FIND_COMPONENTS)
  set(_ocvh_wanted ${OpenCVHeadless_FIND_COMPONENTS})
else()
  set(_ocvh_wanted ${_ocvh_known})
endif()
foreach(_ocvh_c IN LISTS _ocvh_wanted)
  if(NOT _ocvh_c IN_LIST _ocvh_known)
    message(FATAL_ERROR "FindOpenCVHeadless: unknown component '${_ocvh_c}' (known: ${_ocvh_known})")
  endif()
  # A required component makes its dependencies required too.
  if(OpenCVHeadless_FIND_REQUIRED_${_ocvh_c} OR NOT OpenCVHeadless_FIND_COMPONENTS)
    foreach(_ocvh_d IN LISTS _ocvh_deps_${_ocvh_c})
      set(OpenCVHeadless_FIND_REQUIRED_${_ocvh_d} TRUE)
      list(APPEND _ocvh_wanted ${_ocvh_d})
    endforeach()
    set(OpenCVHeadless_FIND_REQUIRED_${_ocvh_c} TRUE)
  endif()
endforeach()
list(REMOVE_DUPLICATES _ocvh_wanted)
set(OpenCVHeadless_FIND_COMPONENTS ${_ocvh_wanted})

find_path(OpenCVHeadless_INCLUDE_DIR NAMES opencv2/core.hpp PATH_SUFFIXES opencv4
          DOC "The folder holding opencv2/core.hpp")

set(OpenCVHeadless_VERSION "")
if(OpenCVHeadless_INCLUDE_DIR AND EXISTS "${OpenCVHeadless_INCLUDE_DIR}/opencv2/core/version.hpp")
  file(STRINGS "${OpenCVHeadless_INCLUDE_DIR}/opencv2/core/version.hpp" _ocvh_version_lines
       REGEX "^#define CV_VERSION_(MAJOR|MINOR|REVISION)[ \t]+[0-9]+")
  foreach(_ocvh_part MAJOR MINOR REVISION)
    string(REGEX REPLACE ".*#define CV_VERSION_${_ocvh_part}[ \t]+([0-9]+).*" "\\1" _ocvh_${_ocvh_part}
           "${_ocvh_version_lines}")
  endforeach()
  set(OpenCVHeadless_VERSION "${_ocvh_MAJOR}.${_ocvh_MINOR}.${_ocvh_REVISION}")
endif()

foreach(_ocvh_c IN LISTS _ocvh_known)
  find_library(OpenCVHeadless_${_ocvh_c}_LIBRARY NAMES opencv_${_ocvh_c} DOC "The opencv_${_ocvh_c} library")
  mark_as_advanced(OpenCVHeadless_${_ocvh_c}_LIBRARY)
  # Found only with everything it links against (the known list runs in dependency order).
  set(OpenCVHeadless_${_ocvh_c}_FOUND FALSE)
  if(OpenCVHeadless_INCLUDE_DIR AND OpenCVHeadless_${_ocvh_c}_LIBRARY)
    set(OpenCVHeadless_${_ocvh_c}_FOUND TRUE)
    foreach(_ocvh_d IN LISTS _ocvh_deps_${_ocvh_c})
      if(NOT OpenCVHeadless_${_ocvh_d}_FOUND)
        set(OpenCVHeadless_${_ocvh_c}_FOUND FALSE)
      endif()
    endforeach()
  endif()
endforeach()
mark_as_advanced(OpenCVHeadless_INCLUDE_DIR)

find_package_handle_standard_args(OpenCVHeadless
  REQUIRED_VARS OpenCVHeadless_INCLUDE_DIR
  VERSION_VAR OpenCVHeadless_VERSION
  HANDLE_COMPONENTS)

if(OpenCVHeadless_FOUND)
  foreach(_ocvh_c IN LISTS _ocvh_known)
    if(OpenCVHeadless_${_ocvh_c}_FOUND AND NOT TARGET OpenCV::${_ocvh_c})
      add_library(OpenCV::${_ocvh_c} UNKNOWN IMPORTED)
      set_target_properties(OpenCV::${_ocvh_c} PROPERTIES
        IMPORTED_LOCATION "${OpenCVHeadless_${_ocvh_c}_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${OpenCVHeadless_INCLUDE_DIR}")
      set(_ocvh_links "")
      foreach(_ocvh_d IN LISTS _ocvh_deps_${_ocvh_c})
        list(APPEND _ocvh_links OpenCV::${_ocvh_d})
      endforeach()
      if(_ocvh_links)
        set_target_properties(OpenCV::${_ocvh_c} PROPERTIES INTERFACE_LINK_LIBRARIES "${_ocvh_links}")
      endif()
    endif()
  endforeach()
endif()
