# Finds the OpenCV modules ccvfh uses (core, imgproc, ml; PNGs are written with libpng, see lib/io/png_codec.hpp).
# Debian ships OpenCVConfig.cmake only in the libopencv-dev meta package, which drags in every
# module (dnn, viz, contrib ...). The per-module -dev packages we install have headers and
# libraries but no config file, so they are located here directly. A full OpenCV install with a
# config file is preferred when present.
# Result: imported target OpenCVModules::opencv and OpenCVModules_FOUND.
find_package(OpenCV 4 QUIET CONFIG COMPONENTS core imgproc ml)
if(OpenCV_FOUND)
  add_library(OpenCVModules::opencv INTERFACE IMPORTED)
  target_include_directories(OpenCVModules::opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(OpenCVModules::opencv INTERFACE ${OpenCV_LIBS})
  set(OpenCVModules_FOUND TRUE)
  return()
endif()

find_path(OpenCVModules_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
set(_ccvfh_cv_libs)
foreach(module core imgproc ml)
  find_library(OpenCVModules_${module}_LIBRARY NAMES opencv_${module})
  list(APPEND _ccvfh_cv_libs OpenCVModules_${module}_LIBRARY)
endforeach()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OpenCVModules REQUIRED_VARS OpenCVModules_INCLUDE_DIR ${_ccvfh_cv_libs})
if(OpenCVModules_FOUND AND NOT TARGET OpenCVModules::opencv)
  add_library(OpenCVModules::opencv INTERFACE IMPORTED)
  target_include_directories(OpenCVModules::opencv SYSTEM INTERFACE ${OpenCVModules_INCLUDE_DIR})
  foreach(module ml imgproc core)
    target_link_libraries(OpenCVModules::opencv INTERFACE ${OpenCVModules_${module}_LIBRARY})
  endforeach()
endif()
