#include "learn/novelty.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

#include "io/input_error.hpp"

namespace ccvfh::learn {
namespace {

double distance(const float* a, const float* b, std::size_t dim) {
  double acc = 0;
  for (std::size_t i = 0; i < dim; ++i) {
    const double d = double(a[i]) - b[i];
    acc += d * d;
  }
  return std::sqrt(acc);
}

// Mean distance from `row` to its k nearest reference rows, leaving out reference row `skip`
// (the row itself, when it is one); fewer than k rows: the mean over those there are.
double nonconformity(const ClassNovelty& c, std::size_t dim, int k, const float* row, std::size_t skip) {
  std::vector<double> d;
  d.reserve(c.rows);
  for (std::size_t r = 0; r < c.rows; ++r)
    if (r != skip) d.push_back(distance(row, c.reference.data() + r * dim, dim));
  if (d.empty()) return 0.0;
  const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(k), d.size());
  std::partial_sort(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(n), d.end());
  return std::accumulate(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(n), 0.0) / static_cast<double>(n);
}

// Two rows at the same place (a frame filmed twice) are at distance 0, whose log is no number;
// far below any distance between two real views.
constexpr double kLeastDistance = 1e-9;

}  // namespace

void fitTail(ClassNovelty& c) {
  double sum = 0, sq = 0;
  for (double a : c.calibration) sum += std::log(std::max(a, kLeastDistance));
  const double n = static_cast<double>(c.calibration.size());
  c.log_mean = n > 0 ? sum / n : 0.0;
  for (double a : c.calibration) {
    const double d = std::log(std::max(a, kLeastDistance)) - c.log_mean;
    sq += d * d;
  }
  // A class whose rows all lie at one distance has no spread to fit: a small one keeps the score
  // a step from 1 to 0 there instead of a division by zero.
  c.log_sd = std::max(n > 1 ? std::sqrt(sq / (n - 1)) : 0.0, 1e-3);
}

void NoveltyOptions::check() const {
  if (neighbours < 1) throw io::InputError("--novelty-neighbours must be at least 1");
  if (max_reference < 2) throw io::InputError("--novelty-reference must be at least 2");
}

NoveltyModel learnNovelty(const std::vector<float>& scaled, const FeatureScaling& scaling, const std::vector<int>& y,
                          int class_count, const NoveltyOptions& o, std::uint64_t seed) {
  o.check();
  const std::size_t dim = scaling.dimension();
  if (scaled.size() != y.size() * dim) throw std::logic_error("learnNovelty: rows and labels differ");
  NoveltyModel m;
  m.dimension = dim;
  m.neighbours = o.neighbours;
  m.scaling = scaling;
  m.classes.resize(static_cast<std::size_t>(class_count));
  std::mt19937_64 rng(seed);
  for (int c = 0; c < class_count; ++c) {
    std::vector<std::size_t> rows;
    for (std::size_t i = 0; i < y.size(); ++i)
      if (y[i] == c) rows.push_back(i);
    std::vector<std::size_t> ref = rows;
    if (ref.size() > o.max_reference) {
      std::shuffle(ref.begin(), ref.end(), rng);
      ref.resize(o.max_reference);
      std::sort(ref.begin(), ref.end());
    }
    ClassNovelty& n = m.classes[static_cast<std::size_t>(c)];
    n.rows = ref.size();
    for (std::size_t r : ref) n.reference.insert(n.reference.end(), scaled.begin() + r * dim, scaled.begin() + (r + 1) * dim);
    for (std::size_t i : rows) {
      const auto self = std::lower_bound(ref.begin(), ref.end(), i);
      const std::size_t skip = self != ref.end() && *self == i ? std::size_t(self - ref.begin()) : ref.size();
      n.calibration.push_back(nonconformity(n, dim, o.neighbours, scaled.data() + i * dim, skip));
    }
    std::sort(n.calibration.begin(), n.calibration.end());
    fitTail(n);
  }
  return m;
}

double noveltyScore(const NoveltyModel& m, int c, const float* row) {
  const ClassNovelty& n = m.classes.at(static_cast<std::size_t>(c));
  const double a = std::max(nonconformity(n, m.dimension, m.neighbours, row, n.rows), kLeastDistance);
  return 0.5 * std::erfc((std::log(a) - n.log_mean) / (n.log_sd * std::sqrt(2.0)));
}

}  // namespace ccvfh::learn
