// Train and evaluate the classifier on a Table I-sized set (6 classes x 630 training rows x 500
// bins, 210 test rows per class) and print wall time and peak memory (getrusage). Baseline:
// OpenCV's own SVM::trainAuto over the same C x gamma grid and fold count, single-threaded.
// Usage: learn_bench [--jobs N] [--folds K] [--skip-baseline] [TRAIN.csv TEST.csv]
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

#include <opencv2/ml.hpp>

#include "io/feature_table.hpp"
#include "learn/svm_classifier.hpp"

namespace {
using namespace ccvfh;

double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double peakMiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // kilobytes on Linux
}

// Gaussian blobs shaped like histograms: non-negative bins, classes in overlapping pairs (as
// apple/tomato share a shape), so the SVM keeps a realistic share of support vectors.
io::FeatureTable blobs(std::size_t per_class, std::uint64_t seed) {
  io::FeatureTable t;
  t.descriptor = "color-cvfh";
  const std::size_t dim = 500;
  std::mt19937_64 means_rng(42);
  std::uniform_real_distribution<float> u(0.f, 10.f);
  std::vector<std::vector<float>> mean(6, std::vector<float>(dim));
  for (int c = 0; c < 6; ++c)
    for (std::size_t i = 0; i < dim; ++i) mean[c][i] = (c % 2 == 1) ? mean[c - 1][i] + u(means_rng) * 0.05f : u(means_rng);
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> noise(0.f, 1.5f);
  std::vector<float> row(dim);
  for (int c = 0; c < 6; ++c)
    for (std::size_t r = 0; r < per_class; ++r) {
      for (std::size_t i = 0; i < dim; ++i) row[i] = std::max(0.f, mean[c][i] + noise(rng));
      t.addRow("blob" + std::to_string(c) + "_" + std::to_string(r), "class" + std::to_string(c), row);
    }
  return t;
}

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  learn::TrainOptions opt;
  opt.jobs = 2;
  bool baseline = true;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--jobs") && i + 1 < argc) opt.jobs = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--folds") && i + 1 < argc) opt.folds = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--skip-baseline")) baseline = false;
    else if (argv[i][0] == '-') {
      std::fprintf(stderr, "usage: learn_bench [--jobs N] [--folds K] [--skip-baseline] [TRAIN.csv TEST.csv]\n");
      return 2;
    } else files.push_back(argv[i]);
  }
  const bool real = files.size() == 2;
  const io::FeatureTable train = real ? io::readFeatureTable(files[0]) : blobs(630, 1);
  const io::FeatureTable test = real ? io::readFeatureTable(files[1]) : blobs(210, 2);
  std::printf("data: %s, train %zu x %zu, test %zu rows\n", real ? "features from files" : "generated blobs", train.rows(),
              train.dimension, test.rows());
  std::printf("grid: %zu C x %zu gamma, %d folds, %d jobs\n", opt.c_grid.size(), opt.gamma_grid.size(), opt.folds,
              opt.jobs);

  // CPU seconds next to wall time: the machine is shared, so wall time alone says little.
  double cpu0 = cpuSeconds();
  auto t0 = std::chrono::steady_clock::now();
  const learn::SvmClassifier model = learn::trainClassifier(train, opt, "train");
  const double train_s = seconds(t0), train_cpu = cpuSeconds() - cpu0;
  const double train_mib = peakMiB();
  cpu0 = cpuSeconds();
  t0 = std::chrono::steady_clock::now();
  const auto predictions = model.predict(test);
  const double eval_s = seconds(t0), eval_cpu = cpuSeconds() - cpu0;
  std::size_t correct = 0;
  for (std::size_t i = 0; i < test.rows(); ++i) correct += model.classes[predictions[i].predicted] == test.labels[i];
  std::printf("ours    : train+grid %.2f s wall, %.2f s CPU (C=%g gamma=%g, %zu SVs), eval %.3f s wall, %.3f s CPU (%zu rows, accuracy %.4f), "
              "peak RSS %.1f MiB after train, %.1f MiB after eval\n",
              train_s, train_cpu, model.c, model.gamma, model.decision.sv_count, eval_s, eval_cpu, test.rows(),
              double(correct) / test.rows(), train_mib, peakMiB());
  if (!baseline) return 0;

  // Baseline on the same standardised rows: trainAuto shuffles with its own RNG and scores
  // plain error, so its choice may differ; the figure of interest is the time.
  std::vector<float> scaled;
  model.scaling.apply(train.values.data(), train.rows(), scaled);
  cv::Mat x(static_cast<int>(train.rows()), static_cast<int>(train.dimension), CV_32F, scaled.data());
  std::vector<int> y(train.rows());
  for (std::size_t i = 0; i < train.rows(); ++i)
    y[i] = static_cast<int>(std::find(model.classes.begin(), model.classes.end(), train.labels[i]) - model.classes.begin());
  auto svm = cv::ml::SVM::create();
  svm->setType(cv::ml::SVM::C_SVC);
  svm->setKernel(cv::ml::SVM::RBF);
  svm->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 1000000, 1e-3));
  const double d = static_cast<double>(train.dimension);
  // ParamGrid is a geometric range [min, max) with a step factor: the same points as our defaults.
  const cv::ml::ParamGrid c_grid(opt.c_grid.front(), opt.c_grid.back() * 1.01, opt.c_grid.size() > 1 ? opt.c_grid[1] / opt.c_grid[0] : 2),
      gamma_grid(opt.gamma_grid.front() / d, opt.gamma_grid.back() * 1.01 / d,
                 opt.gamma_grid.size() > 1 ? opt.gamma_grid[1] / opt.gamma_grid[0] : 2);
  cpu0 = cpuSeconds();
  t0 = std::chrono::steady_clock::now();
  svm->trainAuto(cv::ml::TrainData::create(x, cv::ml::ROW_SAMPLE, cv::Mat(y, true)), opt.folds, c_grid, gamma_grid,
                 cv::ml::SVM::getDefaultGrid(cv::ml::SVM::P), cv::ml::SVM::getDefaultGrid(cv::ml::SVM::NU),
                 cv::ml::SVM::getDefaultGrid(cv::ml::SVM::COEF), cv::ml::SVM::getDefaultGrid(cv::ml::SVM::DEGREE));
  const double base_s = seconds(t0), base_cpu = cpuSeconds() - cpu0;
  std::printf("baseline: OpenCV trainAuto same grid/folds %.2f s wall, %.2f s CPU (C=%g gamma=%g), peak RSS %.1f MiB\n", base_s, base_cpu,
              svm->getC(), svm->getGamma(), peakMiB());
  std::printf("ratio   : ours / trainAuto wall time = %.2f (CPU %.2f)\n", train_s / base_s, train_cpu / base_cpu);
  return 0;
}
