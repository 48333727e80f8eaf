ccvfh_stage_library(ccvfh_describe
  SOURCES color_histogram.cpp principal_extents.cpp surface.cpp normals.cpp smallest_eigenpair.cpp cvfh.cpp descriptor.cpp stock_pcl_module.cpp batch.cpp shards.cpp color_outline.cpp partial_views.cpp plot_module.cpp
  DEPENDS ccvfh_io ccvfh_pcl Threads::Threads)
# The stock-PCL descriptors (*-pcl, our-cvfh, esf, gasd-color), loaded only when one is asked for.
ccvfh_optional_module(ccvfh_describe_pcl SOURCES pcl_descriptors.cpp stock_pcl_entry.cpp DEPENDS ccvfh_describe ccvfh_pcl)
# The descriptor plot (OpenCV drawing), loaded only by `ccvfh-describe plot`.
ccvfh_optional_module(ccvfh_describe_plot SOURCES plot.cpp plot_entry.cpp DEPENDS ccvfh_describe ccvfh_opencv)
