// Training: the seeded grid search over C and gamma, the final fit with OpenCV's C_SVC, and the
// decision functions taken out of it.
#include "learn/svm_classifier.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include <opencv2/ml.hpp>

#include "io/input_error.hpp"
#include "io/parallel_for.hpp"
#include "learn/data_split.hpp"

namespace ccvfh::learn {
namespace {

// libsvm's stopping tolerance (Chang & Lin, "LIBSVM: a library for support vector machines",
// section 4.1). OpenCV's default (FLT_EPSILON, 1000 iterations) stops on the iteration cap on
// histogram data, so the result would depend on an arbitrary count rather than convergence.
const cv::TermCriteria kSolverStop(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 1000000, 1e-3);

cv::Ptr<cv::ml::SVM> fitSvm(const cv::Mat& x, const cv::Mat& y, Kernel kernel, double c, double gamma,
                            const std::vector<double>& weights) {
  auto svm = cv::ml::SVM::create();
  svm->setType(cv::ml::SVM::C_SVC);
  svm->setKernel(kernel == Kernel::Rbf ? cv::ml::SVM::RBF : cv::ml::SVM::LINEAR);
  svm->setC(c);
  if (kernel == Kernel::Rbf) svm->setGamma(gamma);
  svm->setTermCriteria(kSolverStop);
  if (!weights.empty()) svm->setClassWeights(cv::Mat(weights, true));
  svm->train(cv::ml::TrainData::create(x, cv::ml::ROW_SAMPLE, y));
  if (!svm->isTrained()) throw std::runtime_error("cv::ml::SVM::train did not produce a model");
  return svm;
}

// Balanced class weights, w_c = n / (K n_c) (King & Zeng 2001; sklearn's "balanced"): every
// class contributes the same total weight to the hinge loss, so Table II's "others" (45 rows
// against 100) is not traded away for the large classes.
std::vector<double> balancedWeights(const std::vector<int>& y, int class_count) {
  std::vector<double> n(class_count, 0.0);
  for (int c : y) n[c] += 1;
  std::vector<double> w(class_count, 0.0);
  for (int c = 0; c < class_count; ++c) w[c] = n[c] > 0 ? y.size() / (class_count * n[c]) : 0.0;
  return w;
}

cv::Mat toMat(const std::vector<float>& v, std::size_t rows, std::size_t dim) {
  return cv::Mat(static_cast<int>(rows), static_cast<int>(dim), CV_32F, const_cast<float*>(v.data())).clone();
}

// One held-out fold, prepared once and shared read-only by every grid point.
struct Fold {
  cv::Mat train_x, train_y, test_x;
  std::vector<int> train_classes, test_classes;
  std::vector<double> weights;
};

double balancedAccuracy(const std::vector<int>& truth, const std::vector<int>& predicted, int class_count) {
  std::vector<double> hit(class_count, 0), n(class_count, 0);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    n[truth[i]] += 1;
    if (predicted[i] == truth[i]) hit[truth[i]] += 1;
  }
  double sum = 0;
  int present = 0;
  for (int c = 0; c < class_count; ++c)
    if (n[c] > 0) { sum += hit[c] / n[c]; ++present; }
  return present ? sum / present : 0.0;
}


}  // namespace

SvmDecision decisionOf(const cv::ml::SVM& svm, int class_count) {
  SvmDecision d;
  const cv::Mat sv = svm.getSupportVectors();
  d.dimension = static_cast<std::size_t>(sv.cols);
  d.sv_count = static_cast<std::size_t>(sv.rows);
  d.rbf = svm.getKernelType() == cv::ml::SVM::RBF;
  d.gamma = d.rbf ? svm.getGamma() : 0.0;
  d.support_vectors.reserve(d.sv_count * d.dimension);
  for (int s = 0; s < sv.rows; ++s) d.support_vectors.insert(d.support_vectors.end(), sv.ptr<float>(s), sv.ptr<float>(s) + sv.cols);
  cv::Mat alpha, index;
  for (int df = 0; df < class_count * (class_count - 1) / 2; ++df) {
    SvmDecision::Pair p;
    p.rho = svm.getDecisionFunction(df, alpha, index);
    p.alpha.assign(alpha.ptr<double>(0), alpha.ptr<double>(0) + alpha.total());
    p.index.assign(index.ptr<int>(0), index.ptr<int>(0) + index.total());
    d.pairs.push_back(std::move(p));
  }
  return d;
}

namespace {

// Everything the grid search's cells share, built once from the table and the options.
struct GridSearch {
  SvmClassifier model;  // descriptor, classes and the grid with empty fold scores
  std::vector<int> y;
  std::vector<Fold> folds;
};

// The weights ride on the scaling, so the model applies them to every row it classifies.
FeatureScaling weighted(FeatureScaling s, const TrainOptions& o) {
  for (const ColumnWeight& c : o.column_weights)
    for (std::size_t col = c.first; col <= c.last; ++col) s.scale[col] *= c.weight;
  return s;
}

GridSearch prepareGridSearch(const io::FeatureTable& t, const TrainOptions& o, const std::string& file) {
  GridSearch gs;
  SvmClassifier& m = gs.model;
  std::vector<int>& y = gs.y;
  o.check();
  if (o.expect_descriptor && t.descriptor != *o.expect_descriptor)
    throw io::InputError(file, "holds " + t.descriptor + " features, expected " + *o.expect_descriptor,
                         "describe the objects with --descriptor " + *o.expect_descriptor);
  if (o.expect_dimension && t.dimension != *o.expect_dimension)
    throw io::InputError(file, "has dimension " + std::to_string(t.dimension) + ", expected " +
                                   std::to_string(*o.expect_dimension), "check the descriptor settings");
  if (o.expect_parameters && t.parameters != *o.expect_parameters)
    throw io::InputError(file, "descriptor parameters " + t.parameters.dump() + " differ from the expected " +
                                   o.expect_parameters->dump(), "describe the objects with the expected settings");
  if (t.rows() == 0) throw io::InputError(file, "has no rows", "nothing to train on");
  for (const ColumnWeight& c : o.column_weights)
    if (c.last >= t.dimension)
      throw io::InputError(file, "has " + std::to_string(t.dimension) + " feature columns; --column-weights reaches column " +
                                     std::to_string(c.last), "number the columns from 0 to " + std::to_string(t.dimension - 1));

  m.descriptor = t.descriptor;
  m.dimension = t.dimension;
  m.parameters = t.parameters;
  m.kernel = o.kernel;
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    if (t.labels[i].empty())
      throw io::InputError(file, "row " + std::to_string(i + 1) + " (" + t.ids[i] + ") has no label",
                           "training needs a label on every row; describe with --label or drop the row");
    // FileStorage would read a leading '{' or '[' of a string as a map or list.
    if (t.labels[i][0] == '{' || t.labels[i][0] == '[')
      throw io::InputError(file, "row " + std::to_string(i + 1) + ": label \"" + t.labels[i] +
                                     "\" starts with a bracket", "rename the class");
    index.emplace(t.labels[i], 0);
  }
  if (index.size() < 2)
    throw io::InputError(file, "has a single class (" + index.begin()->first + ")", "a classifier needs >= 2 classes");
  for (auto& [name, i] : index) {  // sorted names: the class order does not depend on row order
    i = static_cast<int>(m.classes.size());
    m.classes.push_back(name);
  }
  const int k = static_cast<int>(m.classes.size());
  y.assign(t.rows(), 0);
  m.class_counts.assign(k, 0);
  for (std::size_t i = 0; i < t.rows(); ++i) ++m.class_counts[y[i] = index[t.labels[i]]];
  for (int c = 0; c < k; ++c)
    if (m.class_counts[c] < static_cast<std::size_t>(o.folds))
      throw io::InputError(file, "class \"" + m.classes[c] + "\" has " + std::to_string(m.class_counts[c]) +
                                     " rows, fewer than --folds " + std::to_string(o.folds),
                           "add rows or lower --folds");

  // Folds: scaling is learnt on each fold's training part only, as the final model's is learnt
  // on the training set only; otherwise the held-out score would be optimistic.
  const std::vector<int> fold_of = stratifiedFolds(y, o.folds, o.seed);
  std::vector<Fold>& folds = gs.folds;
  folds.resize(o.folds);
  for (int f = 0; f < o.folds; ++f) {
    std::vector<bool> in_train(t.rows());
    for (std::size_t i = 0; i < t.rows(); ++i) in_train[i] = fold_of[i] != f;
    const io::FeatureTable tr = selectRows(t, in_train, true), te = selectRows(t, in_train, false);
    const FeatureScaling s = weighted(FeatureScaling::learn(tr.values.data(), tr.rows(), t.dimension), o);
    std::vector<float> a, b;
    s.apply(tr.values.data(), tr.rows(), a);
    s.apply(te.values.data(), te.rows(), b);
    Fold& fo = folds[f];
    fo.train_x = toMat(a, tr.rows(), t.dimension);
    fo.test_x = toMat(b, te.rows(), t.dimension);
    for (std::size_t i = 0; i < t.rows(); ++i) (in_train[i] ? fo.train_classes : fo.test_classes).push_back(y[i]);
    fo.train_y = cv::Mat(fo.train_classes, true);
    if (o.class_weights == ClassWeights::Auto) fo.weights = balancedWeights(fo.train_classes, k);
  }

  const std::vector<double> gammas = o.kernel == Kernel::Rbf ? o.gamma_grid : std::vector<double>{0.0};
  CrossValidation& cvr = m.cross_validation;
  cvr.folds = o.folds;
  cvr.seed = o.seed;
  for (double c : o.c_grid)
    for (double g : gammas) {
      GridPoint p;
      p.c = c;
      p.gamma_factor = g;
      p.gamma = g / static_cast<double>(t.dimension);
      p.fold_scores.assign(o.folds, 0.0);
      cvr.grid.push_back(p);
    }
  return gs;
}

// Cell `task` = grid point task / folds, held-out fold task % folds: balanced accuracy.
double scoreCell(const GridSearch& gs, const TrainOptions& o, std::size_t task) {
  const GridPoint& p = gs.model.cross_validation.grid[task / o.folds];
  const Fold& fo = gs.folds[task % o.folds];
  const auto svm = fitSvm(fo.train_x, fo.train_y, o.kernel, p.c, p.gamma, fo.weights);
  std::vector<int> predicted(fo.test_x.rows);
  // Row by row: OpenCV's batch predict would start its own thread pool inside ours.
  for (int r = 0; r < fo.test_x.rows; ++r)
    predicted[r] = static_cast<int>(std::lround(svm->predict(fo.test_x.row(r))));
  return balancedAccuracy(fo.test_classes, predicted, static_cast<int>(gs.model.classes.size()));
}

}  // namespace

std::size_t gridCellCount(const TrainOptions& o) {
  o.check();
  return o.c_grid.size() * (o.kernel == Kernel::Rbf ? o.gamma_grid.size() : 1) * static_cast<std::size_t>(o.folds);
}

std::vector<double> scoreGridCells(const io::FeatureTable& t, const TrainOptions& o, const std::string& file,
                                   std::size_t first, std::size_t last, const io::ProgressCallback& progress) {
  if (first > last || last > gridCellCount(o)) throw std::logic_error("scoreGridCells: cell range out of the grid");
  const GridSearch gs = prepareGridSearch(t, o, file);
  std::vector<double> scores(last - first, 0.0);
  io::parallelFor(scores.size(), o.jobs, [&](std::size_t i) { scores[i] = scoreCell(gs, o, first + i); }, progress);
  return scores;
}

SvmClassifier trainClassifier(const io::FeatureTable& t, const TrainOptions& o, const std::string& file,
                              const io::ProgressCallback& progress, const std::vector<double>* cell_scores) {
  GridSearch gs = prepareGridSearch(t, o, file);
  SvmClassifier& m = gs.model;
  const std::vector<int>& y = gs.y;
  const int k = static_cast<int>(m.classes.size());
  CrossValidation& cvr = m.cross_validation;
  const std::size_t cells = cvr.grid.size() * o.folds;
  if (cell_scores && cell_scores->size() != cells)
    throw std::logic_error("trainClassifier: cell_scores does not hold one score per cell");
  std::vector<double> scores = cell_scores ? *cell_scores : std::vector<double>(cells, 0.0);
  if (!cell_scores) io::parallelFor(cells, o.jobs, [&](std::size_t task) { scores[task] = scoreCell(gs, o, task); }, progress);
  for (std::size_t task = 0; task < cells; ++task) cvr.grid[task / o.folds].fold_scores[task % o.folds] = scores[task];

  // Highest mean score; ties go to the smaller C, then the smaller gamma (the smoother model).
  for (std::size_t i = 0; i < cvr.grid.size(); ++i) {
    GridPoint& p = cvr.grid[i];
    double sum = 0;
    for (double s : p.fold_scores) sum += s;
    p.mean_score = sum / o.folds;
    const GridPoint& b = cvr.grid[cvr.chosen];
    const bool tie = std::fabs(p.mean_score - b.mean_score) <= 1e-12;
    if (i > 0 && (p.mean_score > b.mean_score + 1e-12 ||
                  (tie && (p.c < b.c || (p.c == b.c && p.gamma < b.gamma)))))
      cvr.chosen = i;
  }
  const GridPoint& best = cvr.grid[cvr.chosen];
  m.c = best.c;
  m.gamma = best.gamma;
  m.class_weights_mode = o.class_weights == ClassWeights::Auto ? "auto" : "none";
  if (o.class_weights == ClassWeights::Auto) m.class_weights = balancedWeights(y, k);
  m.scaling = weighted(FeatureScaling::learn(t.values.data(), t.rows(), t.dimension), o);
  std::vector<float> all;
  m.scaling.apply(t.values.data(), t.rows(), all);
  m.svm = fitSvm(toMat(all, t.rows(), t.dimension), cv::Mat(y, true), o.kernel, m.c, m.gamma, m.class_weights);
  m.decision = decisionOf(*m.svm, k);
  // The novelty's space is standardised on the known classes' rows: the background class's
  // spread would otherwise reweigh the bins that tell the objects apart.
  std::vector<bool> known(t.rows());
  for (std::size_t i = 0; i < t.rows(); ++i) known[i] = t.labels[i] != io::kUnknownLabel;
  const io::FeatureTable objects = selectRows(t, known, true);
  const FeatureScaling novelty_scaling = weighted(FeatureScaling::learn(objects.values.data(), objects.rows(), t.dimension), o);
  std::vector<float> for_novelty;
  novelty_scaling.apply(t.values.data(), t.rows(), for_novelty);
  m.novelty = learnNovelty(for_novelty, novelty_scaling, y, k, o.novelty, o.seed);
  m.reject_below = o.reject_below.value_or(objects.rows() < t.rows() ? 0.0 : TrainOptions::kRejectBelow);
  return m;
}

}  // namespace ccvfh::learn
