#pragma once
// The trained SVM as the numbers its one-against-one decision needs: support vectors, and for
// each class pair (0,1), (0,2), ..., (k-2,k-1) its coefficients and offset. Classifying from
// these needs neither OpenCV nor its model parser, whose start-up had been most of
// ccvfh-eval classify's time (docs/results/reproduction.md, "The whole chain").
#include <cstddef>
#include <vector>

namespace ccvfh::learn {

struct SvmDecision {
  struct Pair {
    double rho = 0;              // offset: the pair's value is sum_k alpha_k K(sv_index_k, x) - rho
    std::vector<double> alpha;   // one per support vector the pair uses
    std::vector<int> index;      // rows of support_vectors
  };
  std::size_t dimension = 0;
  bool rbf = true;               // K(a, b) = exp(-gamma |a - b|^2), else a . b
  double gamma = 0;
  std::size_t sv_count = 0;
  std::vector<float> support_vectors;  // sv_count x dimension, row-major
  std::vector<Pair> pairs;             // class_count (class_count - 1) / 2, in the order above

  // The class count the pairs imply (0 when they match none).
  int classCount() const;
  // Votes of `row` (scaled as in training) per class, as OpenCV's SVM::predict counts them
  // (ml/src/svm.cpp, PredictBody): the pair (i, j) votes i when its value is > 0, else j. The
  // kernel is summed in double, where OpenCV rounds each kernel value to float; the answer can
  // differ only where a pair's value is within float rounding of 0.
  std::vector<int> votes(const float* row) const;
  // The class with the most votes, the first of those tied (as SVM::predict).
  static int winner(const std::vector<int>& votes);
  // Whether the sizes and indices agree with each other (a file can be damaged).
  bool consistent() const;
};

}  // namespace ccvfh::learn
