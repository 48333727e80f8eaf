ccvfh_add_test(linkage_test SOURCES linked_libraries_test.cpp DEPENDS ccvfh_io
  TOOLS ccvfh-segment ccvfh-describe ccvfh-train ccvfh-eval ccvfh-grasp ccvfh-synth ccvfh-dataset)
ccvfh_add_test(optional_module_test SOURCES optional_module_test.cpp DEPENDS ccvfh_synthetic_scene
  TOOLS ccvfh-segment ccvfh-describe)
