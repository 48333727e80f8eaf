#include "io/scene_box_labels.hpp"

#include "io/matio_module.hpp"
#include "io/optional_module.hpp"

namespace ccvfh::io {

const MatioModule& matioModule() {
  return moduleTable<MatioModule>(kMatioModule, kMatioEntry, [](const MatioModule& m) {
    return m.labels_size == sizeof(SceneBoxLabels) && m.box_size == sizeof(LabelledBox) && m.read_scene_box_labels;
  });
}

SceneBoxLabels readSceneBoxLabels(const std::filesystem::path& mat) { return matioModule().read_scene_box_labels(mat); }

}  // namespace ccvfh::io
