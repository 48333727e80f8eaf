ccvfh_tool(ccvfh-train SHARED_LIBSTDCXX
  SOURCES main.cpp train_command.cpp split_command.cpp
  DEPENDS ccvfh_learn_train ccvfh_io)
