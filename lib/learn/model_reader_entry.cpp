// The one exported function of libccvfh_learn_opencv.so (model_reader_module.hpp says why it exists).
#include "learn/model_reader_module.hpp"

extern "C" __attribute__((visibility("default"))) const ccvfh::learn::ModelReaderModule* ccvfh_learn_opencv_module() {
  static const ccvfh::learn::ModelReaderModule m{sizeof(ccvfh::learn::SvmClassifier), &ccvfh::learn::readModelText};
  return &m;
}
