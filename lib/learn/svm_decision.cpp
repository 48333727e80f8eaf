#include "learn/svm_decision.hpp"

#include <algorithm>
#include <cmath>

namespace ccvfh::learn {

int SvmDecision::classCount() const {
  for (int k = 2; k * (k - 1) / 2 <= static_cast<int>(pairs.size()); ++k)
    if (k * (k - 1) / 2 == static_cast<int>(pairs.size())) return k;
  return 0;
}

std::vector<int> SvmDecision::votes(const float* row) const {
  std::vector<double> k(sv_count);
  for (std::size_t s = 0; s < sv_count; ++s) {
    const float* v = support_vectors.data() + s * dimension;
    double acc = 0;
    if (rbf) {
      for (std::size_t i = 0; i < dimension; ++i) {
        const double d = double(v[i]) - row[i];
        acc += d * d;
      }
      k[s] = std::exp(-gamma * acc);
    } else {
      for (std::size_t i = 0; i < dimension; ++i) acc += double(v[i]) * row[i];
      k[s] = acc;
    }
  }
  const int classes = classCount();
  std::vector<int> out(static_cast<std::size_t>(classes), 0);
  std::size_t p = 0;
  for (int i = 0; i < classes; ++i)
    for (int j = i + 1; j < classes; ++j, ++p) {
      const Pair& f = pairs[p];
      double sum = -f.rho;
      for (std::size_t t = 0; t < f.alpha.size(); ++t) sum += f.alpha[t] * k[static_cast<std::size_t>(f.index[t])];
      ++out[static_cast<std::size_t>(sum > 0 ? i : j)];
    }
  return out;
}

int SvmDecision::winner(const std::vector<int>& votes) {
  return votes.empty() ? -1 : static_cast<int>(std::max_element(votes.begin(), votes.end()) - votes.begin());
}

bool SvmDecision::consistent() const {
  if (dimension == 0 || sv_count == 0 || support_vectors.size() != sv_count * dimension || classCount() < 2)
    return false;
  for (const Pair& f : pairs) {
    if (f.alpha.empty() || f.alpha.size() != f.index.size()) return false;
    for (int i : f.index)
      if (i < 0 || static_cast<std::size_t>(i) >= sv_count) return false;
  }
  return true;
}

}  // namespace ccvfh::learn
