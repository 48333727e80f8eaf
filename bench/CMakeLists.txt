# Benchmarks: each runs our code and its baseline (stock PCL, the PCL tutorial pipeline, KDL)
# in one process on the same data and prints both and their ratio. Not run by ctest.
foreach(stage IN LISTS CCVFH_STAGES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()

# process/: the baseline programs that bench/process.sh times as whole processes against the tools.
add_subdirectory(process)
