#pragma once
// The multi-class SVM of the paper (OpenCV's C_SVC, one-against-one voting) wrapped with what
// makes it safe to reuse: the descriptor it was trained on, the feature scaling, the class names
// and the cross-validation that chose C and gamma. File layout in docs/learn.md.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/feature_table.hpp"
#include "io/progress.hpp"
#include "learn/feature_scaling.hpp"
#include "learn/novelty.hpp"
#include "learn/svm_decision.hpp"
#include "learn/train_options.hpp"

namespace cv::ml {
class SVM;  // OpenCV's; only training and the model's text need its header
}  // namespace cv::ml

namespace ccvfh::learn {

// One point of the grid search with its score on every fold (balanced accuracy: the mean
// per-class recall of the held-out fold, so that a large class cannot hide a small one).
struct GridPoint {
  double c = 0;
  double gamma = 0;         // absolute, as given to OpenCV (0 for the linear kernel)
  double gamma_factor = 0;  // gamma x dimension, as on the command line
  std::vector<double> fold_scores;
  double mean_score = 0;
};

struct CrossValidation {
  int folds = 0;
  std::uint64_t seed = 0;
  std::string score = "balanced_accuracy";
  std::vector<GridPoint> grid;
  std::size_t chosen = 0;  // index into grid
};

struct Prediction {
  int predicted = -1;     // class index: the SVM's answer, kept when the row is rejected
  double votes = 0;       // share of the one-against-one votes won by `predicted` (1 = unanimous)
  // Novelty score for `predicted` (learn/novelty.hpp); 0 when `predicted` is the background
  // class (io::kUnknownLabel), 1 for a model without novelty.
  double score = 0;
  bool unknown = false;   // the background class, or score below the rejection threshold
};

struct SvmClassifier {
  std::string descriptor;
  std::size_t dimension = 0;
  nlohmann::json parameters = nlohmann::json::object();  // the training features' sidecar parameters
  std::vector<std::string> classes;                        // index order
  std::vector<std::size_t> class_counts;                   // training rows per class
  FeatureScaling scaling;
  Kernel kernel = Kernel::Rbf;
  double c = 1;
  double gamma = 0;
  std::string class_weights_mode = "auto";
  std::vector<double> class_weights;  // per class, as given to SVM::setClassWeights
  CrossValidation cross_validation;
  NoveltyModel novelty;
  double reject_below = 0;  // the default of predict(); TrainOptions::reject_below
  // What predict() uses. `svm` is OpenCV's own, kept to write model.yml; a model read from its
  // cache (loadClassifier) has none.
  SvmDecision decision;
  std::shared_ptr<cv::ml::SVM> svm;
  // Set by loadClassifier: the file's size and the FNV-1a of its bytes (io/content_hash.hpp), found
  // with its checksum or kept in its cache, so that a report names the model without hashing it again.
  std::uintmax_t file_size = 0;
  std::uint64_t file_fnv1a64 = 0;

  // Throws io::InputError naming `file` unless `t` has this model's descriptor, dimension and
  // parameters: a model never predicts on features it was not trained for.
  void checkCompatible(const io::FeatureTable& t, const std::string& file) const;
  // One prediction per row of `t` (call checkCompatible first); rows whose score is below
  // `reject_below` (default: the model's own) are unknown.
  std::vector<Prediction> predict(const io::FeatureTable& t) const { return predict(t, reject_below); }
  std::vector<Prediction> predict(const io::FeatureTable& t, double reject_below) const;
};

// Checks the table (labels present, at least 2 classes, each with >= folds rows, expected
// descriptor), runs the seeded grid search over options.jobs threads and trains the final SVM
// on all rows. `file` names the features in error messages. Progress counts grid x fold fits.
// With `cell_scores` (one per cell, from scoreGridCells over the whole grid), the grid search is
// not run again: the model is the same, byte for byte, as when it is.
SvmClassifier trainClassifier(const io::FeatureTable& t, const TrainOptions& options, const std::string& file,
                              const io::ProgressCallback& progress = {},
                              const std::vector<double>* cell_scores = nullptr);

// The grid search as independent cells, so that a cluster can run them as separate jobs: cell
// i is grid point i / folds (C-major, then gamma, as the model file lists them) held out on fold
// i % folds.
std::size_t gridCellCount(const TrainOptions& options);
// The balanced accuracy of cells [first, last), the same numbers trainClassifier computes.
std::vector<double> scoreGridCells(const io::FeatureTable& t, const TrainOptions& options, const std::string& file,
                                   std::size_t first, std::size_t last, const io::ProgressCallback& progress = {});

// model.yml / model.json (OpenCV FileStorage, format by extension), written atomically.
void saveClassifier(const std::filesystem::path& path, const SvmClassifier& model);
// Throws io::InputError naming the file when it is not a ccvfh model.
SvmClassifier loadClassifier(const std::filesystem::path& path);

// The decision functions of a trained (or read) OpenCV SVM of `class_count` classes.
SvmDecision decisionOf(const cv::ml::SVM& svm, int class_count);

}  // namespace ccvfh::learn
