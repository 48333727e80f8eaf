ccvfh_add_test(ccvfh_eval_classify_cli_test
  SOURCES classify_cli_test.cpp
  DEPENDS ccvfh_io
  TOOLS ccvfh-eval ccvfh-train)
ccvfh_add_test(ccvfh_eval_occluded_objects_test
  SOURCES occluded_objects_test.cpp
  DEPENDS ccvfh_io
  TOOLS ccvfh-eval ccvfh-train ccvfh-describe ccvfh-synth)
ccvfh_add_test(ccvfh_eval_end_to_end_cli_test
  SOURCES end_to_end_cli_test.cpp
  DEPENDS ccvfh_io
  TOOLS ccvfh-eval ccvfh-synth ccvfh-segment ccvfh-dataset)
