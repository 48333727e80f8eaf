ccvfh_stage_library(ccvfh_learn
  SOURCES train_options.cpp feature_scaling.cpp data_split.cpp svm_classifier.cpp svm_model_file.cpp grid_cells.cpp
    novelty.cpp svm_decision.cpp svm_model_cache.cpp
  DEPENDS ccvfh_io ccvfh_opencv Threads::Threads)
ccvfh_unity_group(ccvfh_learn opencv svm_classifier.cpp svm_model_file.cpp grid_cells.cpp)
