#pragma once
// What ccvfh-train can be asked to do. Defaults are chosen so that the Table I training set
// (3,780 x 500) trains with its grid search in well under a minute on 2 cores (docs/learn.md).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "learn/novelty.hpp"

namespace ccvfh::learn {

enum class Kernel { Rbf, Linear };
enum class ClassWeights { Auto, None };

std::string kernelName(Kernel k);       // "rbf" | "linear"
Kernel parseKernel(const std::string& s);  // throws io::InputError naming --kernel

// Standardised columns FIRST..LAST (0-based, inclusive) multiplied by `weight` before the SVM sees
// them, so that one part of a concatenated descriptor counts more or less in the RBF kernel's
// distance (Color-CVFH: 0..191 the colour histogram, 192..499 CVFH). Per-column standardisation
// otherwise gives every bin the same say, whatever part it belongs to.
struct ColumnWeight {
  std::size_t first = 0, last = 0;
  double weight = 1.0;
};
ColumnWeight parseColumnWeight(const std::string& s);  // "FIRST:LAST=W" or "COLUMN=W"; InputError

struct TrainOptions {
  Kernel kernel = Kernel::Rbf;
  // Stratified k-fold cross-validation. 3 folds x 9 grid points keeps the Table I training set
  // (3,780 x 500) within the one-minute budget on 2 cores (bench/learn, docs/learn.md).
  int folds = 3;
  std::uint64_t seed = 0;              // fold assignment; nothing else is random
  // C values tried: decades from libsvm's default C = 1 upwards (on standardised histograms a
  // C below 1 under-fits; above 100 the solver slows down for no gain in our runs).
  std::vector<double> c_grid = {1.0, 10.0, 100.0};
  // RBF gamma values tried, as multiples of 1/dimension (after standardisation the mean squared
  // distance between two rows is about 2 x dimension, so gamma = 1/dimension puts the kernel's
  // width at the scale of the data whatever the descriptor; this is libsvm's default gamma).
  // Ignored by the linear kernel.
  std::vector<double> gamma_grid = {0.5, 1.0, 2.0};
  ClassWeights class_weights = ClassWeights::Auto;  // n / (classes x n_c) per class
  std::vector<ColumnWeight> column_weights;            // none: every standardised column as it is
  int jobs = 1;                        // threads for the grid search; results do not depend on it
  NoveltyOptions novelty;
  // The model's default rejection: a row whose novelty score for its predicted class is below
  // this is predicted unknown (0: never). Unset: kRejectBelow, or 0 when rows labelled unknown
  // train a background class. Both chosen by blocked cross-validation on real frames
  // (docs/scenes.md, "Every segment"): on a room it has examples of, the background class alone
  // scored best, and the novelty score on top of it only cost recall at every threshold tried.
  std::optional<double> reject_below;
  static constexpr double kRejectBelow = 0.01;
  // Refuse training data that differs from what the caller means to train on.
  std::optional<std::string> expect_descriptor;
  std::optional<std::size_t> expect_dimension;
  std::optional<nlohmann::json> expect_parameters;

  void check() const;  // throws io::InputError naming the option
};

}  // namespace ccvfh::learn
