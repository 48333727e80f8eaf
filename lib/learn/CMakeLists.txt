# Two libraries: ccvfh_learn classifies with a trained model and loads it (no OpenCV: ccvfh-eval
# links only this); ccvfh_learn_train trains and writes models with OpenCV's SVM. The parse of a
# model's text, which needs OpenCV, is the module libccvfh_learn_opencv.so (model_reader_module.hpp).
ccvfh_stage_library(ccvfh_learn
  SOURCES train_options.cpp feature_scaling.cpp data_split.cpp novelty.cpp svm_decision.cpp svm_model_cache.cpp
    svm_prediction.cpp model_loading.cpp model_reader_module.cpp
  DEPENDS ccvfh_io Threads::Threads)
ccvfh_stage_library(ccvfh_learn_train
  SOURCES svm_training.cpp svm_model_writer.cpp grid_cells.cpp
  DEPENDS ccvfh_learn ccvfh_io ccvfh_opencv Threads::Threads)
ccvfh_unity_group(ccvfh_learn_train opencv svm_training.cpp svm_model_writer.cpp grid_cells.cpp)
ccvfh_optional_module(ccvfh_learn_opencv SOURCES svm_model_reader.cpp model_reader_entry.cpp
  DEPENDS ccvfh_learn_train ccvfh_opencv)
