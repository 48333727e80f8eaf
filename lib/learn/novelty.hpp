#pragma once
// Open-set rejection (docs/learn.md, "Unknown"): how unlike the training objects of its
// predicted class a row is, as a tail probability of its distance to them, in the manner of the
// nearest-neighbour nonconformity of conformal prediction (Vovk, Gammerman and Shafer,
// "Algorithmic Learning in a Random World", 2005, ch. 2; Papadopoulos, Vovk and Gammerman, 2008).
// A multi-class SVM answers with one of its classes wherever a row lies, so the window blinds of
// a real room come out as a cap with a unanimous vote; the distance to the class's own examples
// tells them apart.
//
// The nonconformity of a row for class c is the mean Euclidean distance, in the model's scaled
// feature space (the space the RBF kernel measures, standardised on the known classes' rows
// only, so that a background class does not change it), to its k nearest reference rows of c. The
// class's calibration is the same number for each of its training rows, leaving the row itself
// out. The score is the tail probability of a row's nonconformity under a log-normal law fitted
// to the class's calibration: the chance that an object of the class, drawn as the training ones
// were, lies at least this far from the rest of its class. The empirical conformal p-value,
// (1 + #{calibration >= a}) / (n + 1), would be distribution-free, but it stops at 1 / (n + 1)
// beyond the farthest training row: on real frames most background segments lie there, so a
// class of 20 examples could reject nothing below 0.05, and the threshold would mean something
// else for every class size. The fitted tail keeps falling with the distance, the same for every
// class (docs/learn.md, "Unknown").
#include <cstddef>
#include <cstdint>
#include <vector>

#include "learn/feature_scaling.hpp"

namespace ccvfh::learn {

struct ClassNovelty {
  std::size_t rows = 0;             // reference rows
  std::vector<float> reference;     // rows x dimension, scaled as the SVM sees them
  std::vector<double> calibration;  // ascending nonconformity of the class's training rows
  double log_mean = 0, log_sd = 1;  // the log-normal law fitted to `calibration`
};

struct NoveltyModel {
  std::size_t dimension = 0;
  int neighbours = 1;
  FeatureScaling scaling;             // of the rows before they are measured
  std::vector<ClassNovelty> classes;  // model class order; empty: a model without it
  bool empty() const { return classes.empty(); }
};

struct NoveltyOptions {
  // k of the nonconformity. On the real frames' blocked cross-validation k = 1 told background
  // from objects a little better than 3 or 5 (docs/learn.md, "Unknown").
  int neighbours = 1;
  // Reference rows kept per class (a seeded sample beyond it) so that the model file stays small;
  // every training row still calibrates.
  std::size_t max_reference = 100;
  void check() const;  // throws io::InputError naming the option
};

// `scaled` is rows x dimension, row-major, scaled by `scaling`; `y` the class index of each row.
NoveltyModel learnNovelty(const std::vector<float>& scaled, const FeatureScaling& scaling, const std::vector<int>& y,
                          int class_count, const NoveltyOptions& options, std::uint64_t seed);

// Fits log_mean and log_sd to the calibration (after reading a model file, say).
void fitTail(ClassNovelty& c);

// The score of `row` (scaled by m.scaling) for class `c`, in [0, 1]: 1 - Phi((ln a - log_mean) / log_sd).
double noveltyScore(const NoveltyModel& m, int c, const float* row);

}  // namespace ccvfh::learn
