add_library(ccvfh_synthetic_scene STATIC synthetic_scene.cpp)
target_include_directories(ccvfh_synthetic_scene PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_compile_options(ccvfh_synthetic_scene PRIVATE ${CCVFH_WARNINGS})
target_link_libraries(ccvfh_synthetic_scene PUBLIC ccvfh_io)

ccvfh_add_test(segment_test
  SOURCES segmentation_test.cpp segments_file_test.cpp plane_fit_test.cpp real_scenes_test.cpp footprint_polygon_test.cpp standing_parts_test.cpp occlusion_merge_test.cpp pixel_normals_test.cpp pixel_mask_test.cpp
  DEPENDS ccvfh_segment ccvfh_evaluate ccvfh_synthetic_scene)
