# See lib/evaluate/CMakeLists.txt: one file per kind of scoring.
ccvfh_tool(ccvfh-eval
  SOURCES main.cpp segmentation_command.cpp classify_command.cpp compare_command.cpp detection_command.cpp overlay_command.cpp score_command.cpp end_to_end_command.cpp grasp_command.cpp
  DEPENDS ccvfh_io ccvfh_evaluate ccvfh_learn ccvfh_segment ccvfh_grasp ccvfh_synth)
# Default for `compare --paper`: the published numbers stored in the source tree.
target_compile_definitions(ccvfh-eval PRIVATE
  CCVFH_PAPER_RESULTS="${PROJECT_SOURCE_DIR}/data-manifests/paper-results.json")
