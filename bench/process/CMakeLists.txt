# The baseline programs of bench/process.sh: what a PCL user would write, built against stock PCL.
add_executable(pcl_tutorial_segment pcl_tutorial_segment.cpp)
add_executable(pcl_cvfh_describe pcl_cvfh_describe.cpp)
add_executable(pcl_user_chain pcl_user_chain.cpp)
target_link_libraries(pcl_user_chain PRIVATE ccvfh_io ccvfh_opencv)
foreach(t pcl_tutorial_segment pcl_cvfh_describe pcl_user_chain)
  target_link_libraries(${t} PRIVATE ccvfh_pcl_io)
  set_target_properties(${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench/process)
endforeach()
