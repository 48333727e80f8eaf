#include "learn/train_options.hpp"

#include <cmath>

#include "io/input_error.hpp"

namespace ccvfh::learn {

std::string kernelName(Kernel k) { return k == Kernel::Rbf ? "rbf" : "linear"; }

Kernel parseKernel(const std::string& s) {
  if (s == "rbf") return Kernel::Rbf;
  if (s == "linear") return Kernel::Linear;
  throw io::InputError("--kernel must be rbf or linear, not \"" + s + "\"");
}

ColumnWeight parseColumnWeight(const std::string& s) {
  const auto bad = [&] {
    return io::InputError("--column-weights \"" + s + "\" is not FIRST:LAST=W or COLUMN=W (0-based columns, W > 0)");
  };
  const std::size_t eq = s.find('=');
  if (eq == std::string::npos) throw bad();
  const std::string range = s.substr(0, eq), w = s.substr(eq + 1);
  const std::size_t colon = range.find(':');
  ColumnWeight c;
  try {
    std::size_t used = 0;
    const auto whole = [&](const std::string& t) {
      if (t.empty() || t[0] == '-' || t[0] == '+') throw bad();
      const unsigned long v = std::stoul(t, &used);
      if (used != t.size()) throw bad();
      return static_cast<std::size_t>(v);
    };
    c.first = whole(range.substr(0, colon));
    c.last = colon == std::string::npos ? c.first : whole(range.substr(colon + 1));
    c.weight = std::stod(w, &used);
    if (used != w.size()) throw bad();
  } catch (const std::logic_error&) {  // std::stoul / std::stod: not a number, or out of range
    throw bad();
  }
  return c;
}

void TrainOptions::check() const {
  if (folds < 2) throw io::InputError("--folds must be >= 2");
  if (jobs < 1) throw io::InputError("--jobs must be >= 1");
  if (c_grid.empty()) throw io::InputError("--c-grid needs at least one value");
  for (double c : c_grid)
    if (!std::isfinite(c) || c <= 0) throw io::InputError("--c-grid values must be finite and > 0");
  if (kernel == Kernel::Rbf) {
    if (gamma_grid.empty()) throw io::InputError("--gamma-grid needs at least one value");
    for (double g : gamma_grid)
      if (!std::isfinite(g) || g <= 0) throw io::InputError("--gamma-grid values must be finite and > 0");
  }
  for (const ColumnWeight& c : column_weights) {
    if (c.first > c.last) throw io::InputError("--column-weights: a range must run from its first column to a later one");
    if (!std::isfinite(c.weight) || c.weight <= 0) throw io::InputError("--column-weights: weights must be finite and > 0");
  }
  novelty.check();
  if (reject_below && !(*reject_below >= 0 && *reject_below <= 1))
    throw io::InputError("--reject-below must be a score in [0, 1]");
  if (expect_dimension && *expect_dimension == 0) throw io::InputError("--expect-dimension must be > 0");
  if (expect_parameters && !expect_parameters->is_object())
    throw io::InputError("--expect-parameters must be a JSON object");
}

}  // namespace ccvfh::learn
