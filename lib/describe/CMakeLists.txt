ccvfh_stage_library(ccvfh_describe
  SOURCES color_histogram.cpp surface.cpp normals.cpp cvfh.cpp descriptor.cpp pcl_descriptors.cpp batch.cpp plot.cpp
  DEPENDS ccvfh_io ccvfh_pcl ccvfh_opencv Threads::Threads)
ccvfh_unity_group(ccvfh_describe pcl descriptor.cpp pcl_descriptors.cpp)
ccvfh_unity_group(ccvfh_describe opencv plot.cpp)
