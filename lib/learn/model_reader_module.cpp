#include "learn/model_reader_module.hpp"

#include "io/optional_module.hpp"

namespace ccvfh::learn {

const ModelReaderModule& modelReaderModule() {
  return io::moduleTable<ModelReaderModule>(kModelReaderModule, kModelReaderEntry, [](const ModelReaderModule& m) {
    return m.classifier_size == sizeof(SvmClassifier) && m.read;
  });
}

}  // namespace ccvfh::learn
