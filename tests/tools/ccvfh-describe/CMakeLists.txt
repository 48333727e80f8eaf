ccvfh_add_test(ccvfh_describe_cli_test
  SOURCES describe_cli_test.cpp describe_shards_test.cpp washington_images_cli_test.cpp
  DEPENDS ccvfh_io
  TOOLS ccvfh-describe ccvfh-synth ccvfh-dataset ccvfh-segment)
