ccvfh_add_test(ccvfh_describe_cli_test
  SOURCES describe_cli_test.cpp describe_shards_test.cpp
  DEPENDS ccvfh_io
  TOOLS ccvfh-describe ccvfh-synth)
