// model.yml's text, already checked against its checksum (model_loading.cpp), parsed by OpenCV's
// FileStorage: the ccvfh node, and OpenCV's own SVM node read with Algorithm::read<SVM>. Built into
// libccvfh_learn_opencv.so, loaded only when a model has no sound cache.
#include <algorithm>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include "io/input_error.hpp"
#include "learn/model_reader_module.hpp"
#include "learn/model_text_format.hpp"
#include "learn/svm_classifier.hpp"

namespace ccvfh::learn {
namespace fs = std::filesystem;
namespace {

template <typename T>
T need(const cv::FileNode& parent, const char* key, const fs::path& file) {
  const cv::FileNode n = parent[key];
  if (n.empty() || n.isNone())
    throw io::InputError(file, std::string("ccvfh/") + key + " is missing", "re-train the model with ccvfh-train");
  T v{};
  n >> v;
  return v;
}

std::vector<double> readDoubles(const cv::FileNode& n) {
  std::vector<double> v;
  for (const auto& x : n) v.push_back(static_cast<double>(x));
  return v;
}

// OpenCV allocates whatever a matrix header claims (rows x cols) before it reads the data, so
// a damaged "rows: 2000000000" costs gigabytes before the parse fails (found by
// fuzz/model_fuzz.cpp). Every matrix node must hold as many data values as its header claims.
void checkMatrices(const cv::FileNode& n, const fs::path& path, int depth = 0) {
  if (depth > 64) throw io::InputError(path, "is nested too deeply", "the model file is damaged; re-train it");
  if (n.isMap() && !n["rows"].empty() && !n["cols"].empty()) {
    const cv::FileNode rows = n["rows"], cols = n["cols"], data = n["data"];
    if (!rows.isInt() || !cols.isInt() || static_cast<int>(rows) < 0 || static_cast<int>(cols) < 0 ||
        (!data.empty() && !data.isSeq()))
      throw io::InputError(path, "holds a matrix with a damaged header", "the model file is damaged; re-train it");
    const long long claimed = static_cast<long long>(static_cast<int>(rows)) * static_cast<int>(cols);
    if (claimed > static_cast<long long>(data.empty() ? 0 : data.size()))
      throw io::InputError(path, "holds a matrix whose header claims more values than it stores",
                           "the model file is damaged; re-train it");
    return;  // its data are numbers: walking each of them took a tenth of ccvfh-eval's start on a scenes model
  }
  if (n.isMap() || n.isSeq())
    for (const auto& child : n) checkMatrices(child, path, depth + 1);
}

// OpenCV's SVM::read sizes its buffers from sv_total / sv_count without checking them: a
// damaged count made ccvfh-eval allocate 24 GB (found by fuzz/model_fuzz.cpp). Check the counts
// against each other before handing the node to OpenCV.
void checkSvmNode(const cv::FileNode& svm, const fs::path& path) {
  auto bad = [&](const std::string& what) {
    throw io::InputError(path, "opencv_ml_svm/" + what, "the model file is damaged; re-train it with ccvfh-train");
  };
  auto count = [&](const cv::FileNode& n, const char* key, int lo, int hi) {
    if (!n[key].isInt()) bad(std::string(key) + " is not an integer");
    const int v = static_cast<int>(n[key]);
    if (v < lo || v > hi) bad(std::string(key) + " is out of range");
    return v;
  };
  if (!svm.isMap()) bad("is missing");
  count(svm, "var_count", 1, 1 << 20);
  const int classes = count(svm, "class_count", 2, 1 << 16);
  const int sv_total = count(svm, "sv_total", 1, 1 << 24);
  const cv::FileNode dfs = svm["decision_functions"];
  if (!dfs.isSeq() || static_cast<int>(dfs.size()) != classes * (classes - 1) / 2)
    bad("decision_functions does not hold one function per class pair");
  for (const auto& df : dfs) {
    if (!df.isMap()) bad("decision_functions holds a non-map");
    const int n = count(df, "sv_count", 1, sv_total);
    if (!df["alpha"].isSeq() || static_cast<int>(df["alpha"].size()) != n) bad("alpha does not hold sv_count values");
    if (!df["index"].empty() && (!df["index"].isSeq() || static_cast<int>(df["index"].size()) != n))
      bad("index does not hold sv_count values");
  }
}

}  // namespace

SvmClassifier readModelText(std::string_view text, const fs::path& path) {
  cv::FileStorage f;
  // OpenCV's parser throws cv::Exception on most damage, but std::length_error / bad_alloc on some
  // (found by fuzz/model_fuzz.cpp: a mangled string length), so everything is caught here.
  try {
    f.open(std::string(text), cv::FileStorage::READ | cv::FileStorage::MEMORY);
  } catch (const std::exception&) {
    throw io::InputError(path, "is not a readable OpenCV YAML/JSON file", "train one with ccvfh-train");
  }
  if (!f.isOpened()) throw io::InputError(path, "is not a readable OpenCV YAML/JSON file", "train one with ccvfh-train");
  const cv::FileNode c = f["ccvfh"];
  if (c.empty() || c.isNone()) throw io::InputError(path, "has no ccvfh node", "it is not a model written by ccvfh-train");
  if (need<std::string>(c, "format", path) != kModelFormat)
    throw io::InputError(path, "is not a " + std::string(kModelFormat) + " model", "re-train it with this ccvfh-train");
  SvmClassifier m;
  // Whatever OpenCV or the JSON parser throws below is a damaged file: loadClassifier says so.
  m.descriptor = need<std::string>(c, "descriptor", path);
  m.dimension = static_cast<std::size_t>(need<int>(c, "dimension", path));
  const std::string params = need<std::string>(c, "parameters", path);
  if (params.rfind(kModelJsonPrefix, 0) != 0) throw io::InputError(path, "ccvfh/parameters is not JSON", "re-train the model");
  m.parameters = nlohmann::json::parse(params.substr(kModelJsonPrefix.size()));
  for (const auto& n : c["classes"]) m.classes.push_back(static_cast<std::string>(n));
  for (const auto& n : c["class_counts"]) m.class_counts.push_back(static_cast<std::size_t>(static_cast<int>(n)));
  m.scaling.mean = readDoubles(c["scaling"]["mean"]);
  m.scaling.scale = readDoubles(c["scaling"]["scale"]);
  m.kernel = parseKernel(need<std::string>(c, "kernel", path));
  m.c = need<double>(c, "C", path);
  m.gamma = need<double>(c, "gamma", path);
  m.class_weights_mode = static_cast<std::string>(c["class_weights"]["mode"]);
  m.class_weights = readDoubles(c["class_weights"]["weights"]);
  const cv::FileNode v = c["cross_validation"];
  m.cross_validation.folds = need<int>(v, "folds", path);
  m.cross_validation.seed = std::stoull(need<std::string>(v, "seed", path));
  m.cross_validation.score = need<std::string>(v, "score", path);
  m.cross_validation.chosen = static_cast<std::size_t>(need<int>(v, "chosen", path));
  for (const auto& g : v["grid"]) {
    GridPoint p;
    p.c = static_cast<double>(g["C"]);
    p.gamma = static_cast<double>(g["gamma"]);
    p.gamma_factor = static_cast<double>(g["gamma_factor"]);
    p.fold_scores = readDoubles(g["fold_scores"]);
    p.mean_score = static_cast<double>(g["mean_score"]);
    m.cross_validation.grid.push_back(p);
  }
  const cv::FileNode nov = c["novelty"];
  checkMatrices(nov, path);
  m.novelty.dimension = m.dimension;
  m.novelty.neighbours = need<int>(nov, "neighbours", path);
  m.novelty.scaling.mean = readDoubles(nov["scaling"]["mean"]);
  m.novelty.scaling.scale = readDoubles(nov["scaling"]["scale"]);
  m.reject_below = need<double>(nov, "reject_below", path);
  for (const auto& n : nov["classes"]) {
    ClassNovelty cn;
    cv::Mat ref;
    n["reference"] >> ref;
    if (ref.type() != CV_32F || ref.cols != static_cast<int>(m.dimension) || ref.rows < 1)
      throw io::InputError(path, "ccvfh/novelty holds a reference that is not rows of the model's dimension",
                           "re-train the model with ccvfh-train");
    cn.rows = static_cast<std::size_t>(ref.rows);
    cn.reference.assign(ref.ptr<float>(0), ref.ptr<float>(0) + ref.total());
    cn.calibration = readDoubles(n["calibration"]);
    if (cn.calibration.empty() || !std::is_sorted(cn.calibration.begin(), cn.calibration.end()))
      throw io::InputError(path, "ccvfh/novelty holds a calibration that is empty or unsorted",
                           "re-train the model with ccvfh-train");
    fitTail(cn);
    m.novelty.classes.push_back(std::move(cn));
  }
  if (m.novelty.neighbours < 1 || m.novelty.classes.size() != m.classes.size() ||
      m.novelty.scaling.mean.size() != m.dimension || m.novelty.scaling.scale.size() != m.dimension)
    throw io::InputError(path, "ccvfh/novelty does not hold one class per model class",
                         "re-train the model with ccvfh-train");
  checkSvmNode(f["opencv_ml_svm"], path);
  checkMatrices(f["opencv_ml_svm"], path);
  m.svm = cv::Algorithm::read<cv::ml::SVM>(f["opencv_ml_svm"]);
  if (m.svm && m.svm->isTrained()) m.decision = decisionOf(*m.svm, static_cast<int>(m.classes.size()));
  if (!m.svm || !m.svm->isTrained() || m.svm->getVarCount() != static_cast<int>(m.dimension) ||
      m.classes.size() < 2 || m.scaling.mean.size() != m.dimension || m.scaling.scale.size() != m.dimension ||
      m.class_counts.size() != m.classes.size() || !m.decision.consistent() || m.decision.dimension != m.dimension)
    throw io::InputError(path, "is inconsistent (SVM, classes and scaling disagree on the dimension or class count)",
                         "re-train the model with ccvfh-train");
  return m;
}

}  // namespace ccvfh::learn
