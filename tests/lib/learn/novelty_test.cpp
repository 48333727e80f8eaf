#include "learn/novelty.hpp"

#include <random>

#include <gtest/gtest.h>

#include "blobs.hpp"
#include "io/input_error.hpp"
#include "learn/svm_classifier.hpp"
#include "support/test_support.hpp"

namespace ccvfh::learn {
namespace {
using testing::blobs;
using testing::smallGrid;


// Rows of class 0's distribution shifted by `shift` in every bin: something no class has seen.
io::FeatureTable shifted(io::FeatureTable t, float shift) {
  for (float& v : t.values) v += shift;
  return t;
}

TEST(Novelty, ScoresAreTailProbabilitiesOfTheClassAndVanishFarFromIt) {
  const auto train = blobs(3, 60, 6, 6.0, 1), same = blobs(3, 200, 6, 6.0, 2);
  const SvmClassifier m = trainClassifier(train, smallGrid(), "train.csv");
  ASSERT_EQ(m.novelty.classes.size(), 3u);
  for (const auto& c : m.novelty.classes) EXPECT_EQ(c.calibration.size(), 60u);
  // Fresh rows of the training distribution: a few per cent below 0.05, as the fitted tail says.
  const auto p = m.predict(same, 0.05);
  std::size_t low = 0;
  for (const auto& r : p) low += r.unknown;
  EXPECT_LT(double(low) / p.size(), 0.12);
  EXPECT_GT(low, 0u);  // the guarantee is two-sided: some of the class's own rows are rejected
  // Far from every class: no chance left, and unknown; nearer, a score between.
  const auto far = m.predict(shifted(blobs(3, 10, 6, 6.0, 4), 40.f), 0.05);
  for (const auto& r : far) {
    EXPECT_LT(r.score, 1e-6);
    EXPECT_TRUE(r.unknown);
  }
  const auto near = m.predict(shifted(blobs(3, 10, 6, 6.0, 4), 1.f), 0.05);
  const auto nearer = m.predict(shifted(blobs(3, 10, 6, 6.0, 4), 0.5f), 0.05);
  double sum_near = 0, sum_nearer = 0;
  for (std::size_t i = 0; i < near.size(); ++i) sum_near += near[i].score, sum_nearer += nearer[i].score;
  EXPECT_LT(sum_near, sum_nearer);
  // Threshold 0: a closed set, never unknown; the SVM's class is kept either way.
  for (const auto& r : m.predict(shifted(blobs(3, 10, 6, 6.0, 4), 40.f), 0.0)) EXPECT_FALSE(r.unknown);
}

TEST(Novelty, TheModelsDefaultThresholdIsTheTrainingOptionsAndSurvivesTheFile) {
  const auto train = blobs(3, 30, 6, 6.0, 1), test = shifted(blobs(3, 10, 6, 6.0, 7), 3.f);
  TrainOptions o = smallGrid();
  o.reject_below = 0.2;
  o.novelty.neighbours = 2;
  o.novelty.max_reference = 10;  // sampled: 10 reference rows, all 30 calibrate
  const SvmClassifier m = trainClassifier(train, o, "train.csv");
  EXPECT_EQ(m.novelty.classes[0].rows, 10u);
  EXPECT_EQ(m.novelty.classes[0].calibration.size(), 30u);
  test::ScratchDir dir;
  saveClassifier(dir.path() / "m.yml", m);
  const SvmClassifier back = loadClassifier(dir.path() / "m.yml");
  EXPECT_DOUBLE_EQ(back.reject_below, 0.2);
  EXPECT_EQ(back.novelty.neighbours, 2);
  const auto a = m.predict(test), b = back.predict(test);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].predicted, b[i].predicted);
    EXPECT_DOUBLE_EQ(a[i].score, b[i].score);
    EXPECT_EQ(a[i].unknown, a[i].score < 0.2);
    EXPECT_EQ(a[i].unknown, b[i].unknown);
  }
}

TEST(Novelty, RowsLabelledUnknownTrainABackgroundClassWhosePredictionsAreUnknown) {
  io::FeatureTable train = blobs(3, 30, 6, 6.0, 1);
  for (std::size_t i = 0; i < train.rows(); ++i)
    if (train.labels[i] == "class2") train.labels[i] = io::kUnknownLabel;
  const SvmClassifier m = trainClassifier(train, smallGrid(), "train.csv");
  const io::FeatureTable test = blobs(3, 10, 6, 6.0, 9);
  const auto p = m.predict(test, 0.0);
  std::size_t background = 0;
  for (std::size_t i = 0; i < test.rows(); ++i) {
    if (test.labels[i] != "class2") continue;
    background += p[i].unknown && p[i].score == 0.0;
  }
  EXPECT_GE(background, 9u);
}

TEST(Novelty, TheDefaultThresholdRejectsUnlessABackgroundClassWasLearnt) {
  io::FeatureTable train = blobs(3, 30, 6, 6.0, 1);
  EXPECT_DOUBLE_EQ(trainClassifier(train, smallGrid(), "t.csv").reject_below, TrainOptions::kRejectBelow);
  for (std::size_t i = 0; i < train.rows(); ++i)
    if (train.labels[i] == "class2") train.labels[i] = io::kUnknownLabel;
  const SvmClassifier bg = trainClassifier(train, smallGrid(), "t.csv");
  EXPECT_DOUBLE_EQ(bg.reject_below, 0.0);
  // The novelty's space is standardised on the two known classes alone.
  io::FeatureTable known = blobs(2, 30, 6, 6.0, 1);
  EXPECT_EQ(bg.novelty.scaling.mean, trainClassifier(known, smallGrid(), "k.csv").scaling.mean);
}

TEST(Novelty, BadOptionsAreInputErrors) {
  TrainOptions o;
  o.reject_below = 1.5;
  EXPECT_THROW(o.check(), io::InputError);
  o.reject_below = 0.05;
  o.novelty.neighbours = 0;
  EXPECT_THROW(o.check(), io::InputError);
}

}  // namespace
}  // namespace ccvfh::learn
