ccvfh_stage_library(ccvfh_segment
  SOURCES segment_options.cpp segmentation.cpp plane_fit.cpp pixel_grid.cpp pixel_normals.cpp region_growing.cpp standing_parts.cpp occlusion_merge.cpp
          support_surface.cpp organized_segmentation.cpp ransac_euclidean.cpp segments_file.cpp
  DEPENDS ccvfh_io ccvfh_pcl ccvfh_opencv)
target_sources(ccvfh_segment PRIVATE scene_batch.cpp)
target_sources(ccvfh_segment PRIVATE overlay.cpp)
