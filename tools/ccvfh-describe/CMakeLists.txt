ccvfh_tool(ccvfh-describe
  SOURCES main.cpp describe_command.cpp describe_options.cpp matched_segments.cpp merge_command.cpp size_gate.cpp
  DEPENDS ccvfh_describe ccvfh_evaluate ccvfh_io)
