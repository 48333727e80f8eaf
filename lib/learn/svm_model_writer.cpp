// model.yml: OpenCV's own SVM node ("opencv_ml_svm", as SVM::save writes it) next to a "ccvfh"
// node with everything needed to refuse wrong features and to reproduce the training, and a
// checksum of the whole text as the ccvfh node's last key; and its cache, model.yml.cbor.
#include <cctype>

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include "io/atomic_file.hpp"
#include "io/content_hash.hpp"
#include "learn/model_text_format.hpp"
#include "learn/svm_classifier.hpp"
#include "learn/svm_model_cache.hpp"

namespace ccvfh::learn {
namespace fs = std::filesystem;
namespace {

bool isJson(const fs::path& p) {
  std::string ext = p.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".json";
}

template <typename T>
void writeSeq(cv::FileStorage& f, const char* key, const std::vector<T>& v) {
  f << key << "[";
  for (const T& x : v) f << x;
  f << "]";
}

}  // namespace

void saveClassifier(const fs::path& path, const SvmClassifier& m) {
  // In memory first, then one atomic write: FileStorage picks the format from the name, and the
  // temporary name of io::writeAtomicVia would lose the extension.
  // Number arrays as base64 (FileStorage's own encoding, read back transparently): a Color-CVFH
  // model with its novelty rows is about 300,000 numbers, a third of the text and of the parse
  // time that every ccvfh-eval classify pays at start-up.
  cv::FileStorage f(isJson(path) ? ".json" : ".yml",
                    cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::BASE64 |
                        (isJson(path) ? cv::FileStorage::FORMAT_JSON : cv::FileStorage::FORMAT_YAML));
  f << "opencv_ml_svm" << "{";
  m.svm->write(f);
  f << "}";
  f << "ccvfh" << "{";
  f << "format" << kModelFormat;
  f << "descriptor" << m.descriptor;
  f << "dimension" << static_cast<int>(m.dimension);
  // JSON text behind a prefix: FileStorage reads a string that starts with '{' as a map opener.
  f << "parameters" << std::string(kModelJsonPrefix) + m.parameters.dump();
  writeSeq(f, "classes", m.classes);
  std::vector<int> counts(m.class_counts.begin(), m.class_counts.end());
  writeSeq(f, "class_counts", counts);
  f << "scaling" << "{" << "method" << "standardise";
  writeSeq(f, "mean", m.scaling.mean);
  writeSeq(f, "scale", m.scaling.scale);
  f << "}";
  f << "kernel" << kernelName(m.kernel);
  f << "C" << m.c;
  f << "gamma" << m.gamma;
  f << "class_weights" << "{" << "mode" << m.class_weights_mode;
  writeSeq(f, "weights", m.class_weights);
  f << "}";
  const CrossValidation& cvr = m.cross_validation;
  f << "cross_validation" << "{";
  f << "folds" << cvr.folds;
  f << "seed" << std::to_string(cvr.seed);  // a string: FileStorage has no 64-bit integers
  f << "score" << cvr.score;
  f << "chosen" << static_cast<int>(cvr.chosen);
  f << "grid" << "[";
  for (const GridPoint& p : cvr.grid) {
    f << "{" << "C" << p.c << "gamma" << p.gamma << "gamma_factor" << p.gamma_factor;
    writeSeq(f, "fold_scores", p.fold_scores);
    f << "mean_score" << p.mean_score << "}";
  }
  f << "]";
  f << "}";
  f << "novelty" << "{";
  f << "neighbours" << m.novelty.neighbours;
  f << "scaling" << "{" << "method" << "standardise";
  writeSeq(f, "mean", m.novelty.scaling.mean);
  writeSeq(f, "scale", m.novelty.scaling.scale);
  f << "}";
  f << "reject_below" << m.reject_below;
  f << "classes" << "[";
  for (const ClassNovelty& n : m.novelty.classes) {
    f << "{" << "reference"
      << cv::Mat(static_cast<int>(n.rows), static_cast<int>(m.dimension), CV_32F, const_cast<float*>(n.reference.data()));
    writeSeq(f, "calibration", n.calibration);
    f << "}";
  }
  f << "]";
  f << "}";
  f << kChecksumKey.c_str() << kChecksumPrefix + kChecksumPlaceholder;
  f << "}";
  std::string text = f.releaseAndGetString();
  const std::size_t at = text.rfind(kChecksumPrefix + kChecksumPlaceholder) + kChecksumPrefix.size();
  text.replace(at, kChecksumPlaceholder.size(), io::hex64(io::fnv1a64(text.data(), text.size())));
  // The cache first: if the model's write fails, the cache names another text and is ignored.
  io::writeFileAtomic(modelCachePath(path), modelCacheBytes(m, text));
  io::writeFileAtomic(path, text);
}

}  // namespace ccvfh::learn
