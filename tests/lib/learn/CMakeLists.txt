ccvfh_add_test(learn_test
  SOURCES feature_scaling_test.cpp data_split_test.cpp svm_classifier_test.cpp grid_cells_test.cpp novelty_test.cpp
  DEPENDS ccvfh_learn_train ccvfh_io)
