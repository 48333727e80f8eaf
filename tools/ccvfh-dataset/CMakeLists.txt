ccvfh_tool(ccvfh-dataset SOURCES main.cpp manifest_commands.cpp truth_commands.cpp box_truth_commands.cpp scene_robot_commands.cpp DEPENDS ccvfh_io ccvfh_evaluate)
