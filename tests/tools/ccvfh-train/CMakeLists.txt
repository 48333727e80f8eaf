ccvfh_add_test(ccvfh_train_cli_test
  SOURCES train_cli_test.cpp train_cells_test.cpp
  DEPENDS ccvfh_io
  TOOLS ccvfh-train)
