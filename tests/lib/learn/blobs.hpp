#pragma once
// Separable Gaussian blobs as a feature table: class c has mean `separation` in bin c, 0 elsewhere.
#include <random>
#include <string>

#include "io/feature_table.hpp"
#include "learn/train_options.hpp"

namespace ccvfh::learn::testing {

inline io::FeatureTable blobs(int classes, int per_class, std::size_t dim, double separation, std::uint64_t seed,
                              const std::string& descriptor = "cvfh") {
  io::FeatureTable t;
  t.descriptor = descriptor;
  t.parameters = {{"normal_radius", 0.02}};
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> noise(0.f, 1.f);
  std::vector<float> row(dim);
  for (int c = 0; c < classes; ++c)
    for (int r = 0; r < per_class; ++r) {
      // Bin 0 has a range 1000 times the others: without scaling it would swamp the RBF kernel.
      for (std::size_t i = 0; i < dim; ++i) row[i] = noise(rng) * (i == 0 ? 1000.f : 1.f);
      row[1 + c % (dim - 1)] += static_cast<float>(separation);
      t.addRow("obj" + std::to_string(c) + "_" + std::to_string(r), "class" + std::to_string(c), row);
    }
  return t;
}

// A grid of 2 x 2 points, 3 folds: enough to choose, quick to fit.
inline TrainOptions smallGrid() {
  TrainOptions o;
  o.c_grid = {1, 10};
  o.gamma_grid = {0.5, 1};
  o.folds = 3;
  o.seed = 5;
  return o;
}

}  // namespace ccvfh::learn::testing
