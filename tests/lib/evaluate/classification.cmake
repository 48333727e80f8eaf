# Classification scoring and the paper-layout comparison (lib/evaluate/classification.cmake).
ccvfh_add_test(evaluate_classification_test
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/classification_metrics_test.cpp ${CMAKE_CURRENT_LIST_DIR}/comparison_table_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/end_to_end_test.cpp
  DEPENDS ccvfh_evaluate ccvfh_io)
target_compile_definitions(evaluate_classification_test PRIVATE
  CCVFH_PAPER_RESULTS="${PROJECT_SOURCE_DIR}/data-manifests/paper-results.json")
