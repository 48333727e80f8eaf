// The one exported function of libccvfh_io_matio.so (matio_module.hpp says why it exists).
#include "io/matio_module.hpp"

extern "C" __attribute__((visibility("default"))) const ccvfh::io::MatioModule* ccvfh_io_matio_module() {
  using namespace ccvfh::io;
  static const MatioModule m{sizeof(SceneBoxLabels), sizeof(LabelledBox), &readSceneBoxLabelsWithMatio};
  return &m;
}
