ccvfh_stage_library(ccvfh_segment
  SOURCES segment_options.cpp segmentation.cpp plane_fit.cpp pixel_grid.cpp pixel_normals.cpp region_growing.cpp standing_parts.cpp part_colour.cpp occlusion_merge.cpp
          footprint_polygon.cpp captured_object.cpp capture_set.cpp
          support_surface.cpp organized_segmentation.cpp segments_file.cpp stock_pcl_module.cpp overlay_module.cpp
          segmentation_labels.cpp
  DEPENDS ccvfh_io ccvfh_pcl ccvfh_opencv)
target_sources(ccvfh_segment PRIVATE scene_batch.cpp)
target_sources(ccvfh_segment PRIVATE overlay.cpp)
# Boost.Geometry's templates compile alone rather than in every batch's translation unit.
ccvfh_unity_group(ccvfh_segment boost_geometry footprint_polygon.cpp)
# The paper's method on stock PCL, loaded only when --method ransac-euclidean needs it.
ccvfh_optional_module(ccvfh_segment_pcl SOURCES ransac_euclidean.cpp stock_pcl_entry.cpp DEPENDS ccvfh_segment ccvfh_pcl)
# ccvfh-segment --overlay's drawing, loaded when a scene first asks for it (overlay_module.hpp).
ccvfh_optional_module(ccvfh_segment_overlay SOURCES overlay_entry.cpp DEPENDS ccvfh_segment ccvfh_opencv)
