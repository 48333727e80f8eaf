ccvfh_add_test(ccvfh_grasp_tool_test
  SOURCES grasp_tool_test.cpp
  DEPENDS Eigen3::Eigen nlohmann_json::nlohmann_json
  TOOLS ccvfh-grasp ccvfh-synth ccvfh-segment ccvfh-dataset)
