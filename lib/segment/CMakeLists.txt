ccvfh_stage_library(ccvfh_segment
  SOURCES segment_options.cpp segmentation.cpp plane_fit.cpp pixel_grid.cpp pixel_normals.cpp region_growing.cpp standing_parts.cpp occlusion_merge.cpp
          support_surface.cpp organized_segmentation.cpp ransac_euclidean.cpp segments_file.cpp
  DEPENDS ccvfh_io ccvfh_pcl ccvfh_opencv)
target_sources(ccvfh_segment PRIVATE scene_batch.cpp)
target_sources(ccvfh_segment PRIVATE overlay.cpp)
ccvfh_unity_group(ccvfh_segment pcl organized_segmentation.cpp ransac_euclidean.cpp segmentation.cpp segments_file.cpp)
ccvfh_unity_group(ccvfh_segment opencv standing_parts.cpp)
ccvfh_unity_group(ccvfh_segment pcl_opencv support_surface.cpp)
