ccvfh_add_test(describe_test
  SOURCES color_histogram_test.cpp principal_extents_test.cpp cvfh_test.cpp descriptor_test.cpp surface_test.cpp smallest_eigenpair_test.cpp shards_test.cpp color_options_test.cpp partial_views_test.cpp washington_images_describe_test.cpp
  DEPENDS ccvfh_describe ccvfh_pcl ccvfh_opencv)
