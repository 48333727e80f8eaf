# Two kinds of scoring share this stage: segmentation (segmentation.cmake) and classification
# with the paper's tables (classification.cmake). Each file appends to CCVFH_EVALUATE_SOURCES.
set(CCVFH_EVALUATE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/segment_truth.cpp ${CMAKE_CURRENT_SOURCE_DIR}/box_truth.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/grasp_truth.cpp)
# Grasps are scored against ccvfh-synth's own shapes.
list(APPEND CCVFH_EVALUATE_DEPENDS ccvfh_synth ccvfh_grasp)
include(${CMAKE_CURRENT_SOURCE_DIR}/segmentation.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/classification.cmake OPTIONAL)
if(CCVFH_EVALUATE_SOURCES)
  ccvfh_stage_library(ccvfh_evaluate SOURCES ${CCVFH_EVALUATE_SOURCES} DEPENDS ccvfh_io ${CCVFH_EVALUATE_DEPENDS})
  # The confusion matrix and the grasp overlay (OpenCV imgproc), loaded only when drawn.
  ccvfh_optional_module(ccvfh_evaluate_draw SOURCES confusion_image.cpp grasp_overlay.cpp draw_entry.cpp
    DEPENDS ccvfh_evaluate ccvfh_grasp ccvfh_segment ccvfh_opencv)
else()
  add_library(ccvfh_evaluate INTERFACE)
  target_link_libraries(ccvfh_evaluate INTERFACE ccvfh_io)
endif()
