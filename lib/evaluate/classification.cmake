# Classification scoring (paper eq. 5-8, Tables I and II) and the side-by-side comparison.
list(APPEND CCVFH_EVALUATE_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/classification_metrics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/classification_report.cpp
  ${CMAKE_CURRENT_LIST_DIR}/comparison_table.cpp
  ${CMAKE_CURRENT_LIST_DIR}/end_to_end.cpp
  ${CMAKE_CURRENT_LIST_DIR}/draw_module.cpp)
