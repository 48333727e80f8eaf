#include "learn/svm_classifier.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/ml.hpp>

#include "io/content_hash.hpp"
#include "learn/grid_cells.hpp"
#include "learn/svm_model_cache.hpp"

#include "blobs.hpp"
#include "io/input_error.hpp"
#include "support/test_support.hpp"

namespace ccvfh::learn {
namespace {
using testing::blobs;
using testing::smallGrid;


double accuracy(const SvmClassifier& m, const io::FeatureTable& t) {
  const auto p = m.predict(t);
  std::size_t ok = 0;
  for (std::size_t i = 0; i < t.rows(); ++i) ok += m.classes[p[i].predicted] == t.labels[i];
  return double(ok) / t.rows();
}

TEST(SvmClassifier, LearnsSeparableBlobsDespiteAWideBin) {
  const auto train = blobs(3, 30, 6, 6.0, 1), test = blobs(3, 20, 6, 6.0, 2);
  const SvmClassifier m = trainClassifier(train, smallGrid(), "train.csv");
  EXPECT_EQ(m.classes, (std::vector<std::string>{"class0", "class1", "class2"}));
  EXPECT_EQ(m.cross_validation.grid.size(), 4u);
  for (const auto& p : m.cross_validation.grid) EXPECT_EQ(p.fold_scores.size(), 3u);
  EXPECT_GE(accuracy(m, test), 0.95);
  // The wide bin 0 was standardised: its scale is about 1/1000.
  EXPECT_NEAR(m.scaling.scale[0], 1e-3, 3e-4);
}

TEST(SvmClassifier, VotesRecomputedFromDecisionFunctionsAgreeWithOpenCv) {
  const auto train = blobs(4, 20, 5, 3.0, 3), test = blobs(4, 10, 5, 3.0, 4);
  for (Kernel k : {Kernel::Rbf, Kernel::Linear}) {
    TrainOptions o = smallGrid();
    o.kernel = k;
    const SvmClassifier m = trainClassifier(train, o, "train.csv");
    std::vector<float> x;
    m.scaling.apply(test.values.data(), test.rows(), x);
    for (std::size_t r = 0; r < test.rows(); ++r) {
      const cv::Mat row(1, static_cast<int>(m.dimension), CV_32F, x.data() + r * m.dimension);
      const int opencv = static_cast<int>(m.svm->predict(row));
      const int ours = SvmDecision::winner(decisionOf(*m.svm, 4).votes(x.data() + r * m.dimension));
      EXPECT_EQ(ours, opencv) << "row " << r << " kernel " << kernelName(k);
    }
  }
}

TEST(SvmClassifier, ByteIdenticalModelWhateverTheJobs) {
  test::ScratchDir dir;
  const auto train = blobs(3, 15, 4, 2.0, 9);
  TrainOptions o = smallGrid();
  o.jobs = 1;
  saveClassifier(dir / "a.yml", trainClassifier(train, o, "t.csv"));
  o.jobs = 3;
  saveClassifier(dir / "b.yml", trainClassifier(train, o, "t.csv"));
  EXPECT_EQ(test::readText(dir / "a.yml"), test::readText(dir / "b.yml"));
}

TEST(SvmClassifier, SavedModelKeepsScalingAndPredictsTheSame) {
  test::ScratchDir dir;
  const auto train = blobs(3, 20, 5, 4.0, 11), test = blobs(3, 10, 5, 4.0, 12);
  const SvmClassifier m = trainClassifier(train, smallGrid(), "t.csv");
  for (const char* name : {"m.yml", "m.json"}) {
    saveClassifier(dir / name, m);
    const SvmClassifier r = loadClassifier(dir / name);
    EXPECT_EQ(r.scaling.mean, m.scaling.mean) << name;
    EXPECT_EQ(r.scaling.scale, m.scaling.scale) << name;
    EXPECT_EQ(r.parameters, m.parameters) << name;
    EXPECT_EQ(r.classes, m.classes);
    EXPECT_EQ(r.cross_validation.grid.size(), m.cross_validation.grid.size());
    EXPECT_EQ(r.cross_validation.chosen, m.cross_validation.chosen);
    EXPECT_EQ(r.c, m.c);
    EXPECT_EQ(r.gamma, m.gamma);
    // The file's identity, found with its checksum, is that of the file's bytes.
    const std::string bytes = test::readText(dir / name);
    EXPECT_EQ(r.file_size, bytes.size()) << name;
    EXPECT_EQ(r.file_fnv1a64, io::fnv1a64(bytes.data(), bytes.size())) << name;
    const auto a = m.predict(test), b = r.predict(test);
    for (std::size_t i = 0; i < test.rows(); ++i) {
      EXPECT_EQ(a[i].predicted, b[i].predicted);
      EXPECT_EQ(a[i].score, b[i].score);
    }
  }
}

// A model read from its cache (model.yml.cbor) and one read from model.yml alone are the same
// model: the same numbers, the same predictions, bit for bit, and the file's identity.
void expectSameModel(const SvmClassifier& a, const SvmClassifier& b) {
  EXPECT_EQ(a.descriptor, b.descriptor);
  EXPECT_EQ(a.parameters, b.parameters);
  EXPECT_EQ(a.classes, b.classes);
  EXPECT_EQ(a.class_counts, b.class_counts);
  EXPECT_EQ(a.scaling.mean, b.scaling.mean);
  EXPECT_EQ(a.scaling.scale, b.scaling.scale);
  EXPECT_EQ(a.c, b.c);
  EXPECT_EQ(a.gamma, b.gamma);
  EXPECT_EQ(a.class_weights, b.class_weights);
  EXPECT_EQ(a.cross_validation.seed, b.cross_validation.seed);
  EXPECT_EQ(a.cross_validation.chosen, b.cross_validation.chosen);
  ASSERT_EQ(a.cross_validation.grid.size(), b.cross_validation.grid.size());
  for (std::size_t i = 0; i < a.cross_validation.grid.size(); ++i)
    EXPECT_EQ(a.cross_validation.grid[i].fold_scores, b.cross_validation.grid[i].fold_scores);
  EXPECT_EQ(a.reject_below, b.reject_below);
  EXPECT_EQ(a.decision.support_vectors, b.decision.support_vectors);
  ASSERT_EQ(a.decision.pairs.size(), b.decision.pairs.size());
  for (std::size_t i = 0; i < a.decision.pairs.size(); ++i) {
    EXPECT_EQ(a.decision.pairs[i].rho, b.decision.pairs[i].rho);
    EXPECT_EQ(a.decision.pairs[i].alpha, b.decision.pairs[i].alpha);
    EXPECT_EQ(a.decision.pairs[i].index, b.decision.pairs[i].index);
  }
  ASSERT_EQ(a.novelty.classes.size(), b.novelty.classes.size());
  for (std::size_t i = 0; i < a.novelty.classes.size(); ++i) {
    EXPECT_EQ(a.novelty.classes[i].reference, b.novelty.classes[i].reference);
    EXPECT_EQ(a.novelty.classes[i].calibration, b.novelty.classes[i].calibration);
    EXPECT_EQ(a.novelty.classes[i].log_sd, b.novelty.classes[i].log_sd);
  }
  EXPECT_EQ(a.file_size, b.file_size);
  EXPECT_EQ(a.file_fnv1a64, b.file_fnv1a64);
}

TEST(SvmClassifier, TheCacheGivesTheModelThatTheFileAloneGives) {
  test::ScratchDir dir;
  const auto train = blobs(3, 20, 5, 1.5, 21), test = blobs(3, 10, 5, 1.5, 22);
  for (const char* name : {"m.yml", "m.json"}) {
    saveClassifier(dir / name, trainClassifier(train, smallGrid(), "t.csv"));
    ASSERT_TRUE(std::filesystem::is_regular_file(modelCachePath(dir / name))) << name;
    const SvmClassifier cached = loadClassifier(dir / name);
    EXPECT_FALSE(cached.svm) << name << ": not read from its cache";
    const std::string cache = test::readText(modelCachePath(dir / name));
    std::filesystem::remove(modelCachePath(dir / name));
    const SvmClassifier plain = loadClassifier(dir / name);
    EXPECT_TRUE(plain.svm) << name;
    expectSameModel(cached, plain);
    const auto a = cached.predict(test), b = plain.predict(test);
    for (std::size_t i = 0; i < test.rows(); ++i) {
      EXPECT_EQ(a[i].predicted, b[i].predicted);
      EXPECT_EQ(a[i].votes, b[i].votes);
      EXPECT_EQ(a[i].score, b[i].score);
    }
    // A damaged cache, anywhere, is ignored: the model is read from the file.
    for (const std::size_t at : {std::size_t{3}, std::size_t{20}, cache.size() / 2, cache.size() - 20, cache.size() - 2}) {
      std::string bad = cache;
      bad[at] = static_cast<char>(bad[at] ^ 0x10);
      test::writeText(modelCachePath(dir / name), bad);
      const SvmClassifier r = loadClassifier(dir / name);
      EXPECT_TRUE(r.svm) << name << ": a cache damaged at byte " << at << " was used";
      expectSameModel(r, plain);
    }
    test::writeText(modelCachePath(dir / name), cache.substr(0, cache.size() / 2));
    EXPECT_TRUE(loadClassifier(dir / name).svm) << name << ": a truncated cache was used";
    // The cache names its text: beside a model.yml edited after training it is not used, and the
    // edited text is refused by its checksum as it is without a cache.
    test::writeText(modelCachePath(dir / name), cache);
    std::string text = test::readText(dir / name);
    const std::size_t digit = text.find_first_of("123456789", text.size() / 2);
    text[digit] = text[digit] == '9' ? '8' : '9';
    test::writeText(dir / name, text);
    try {
      loadClassifier(dir / name);
      ADD_FAILURE() << name << ": an edited model loaded through its cache";
    } catch (const io::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("checksum"), std::string::npos) << e.what();
    }
  }
}

TEST(SvmClassifier, ACacheOfAnotherModelIsIgnored) {
  test::ScratchDir dir;
  saveClassifier(dir / "a.yml", trainClassifier(blobs(3, 15, 4, 2.0, 31), smallGrid(), "t.csv"));
  saveClassifier(dir / "b.yml", trainClassifier(blobs(3, 15, 4, 2.0, 32), smallGrid(), "t.csv"));
  // b's text beside a's cache, as a model copied over another leaves them.
  std::filesystem::copy_file(dir / "b.yml", dir / "a.yml", std::filesystem::copy_options::overwrite_existing);
  const SvmClassifier r = loadClassifier(dir / "a.yml");
  EXPECT_TRUE(r.svm) << "a.yml's stale cache was used";
  std::filesystem::remove(modelCachePath(dir / "b.yml"));
  expectSameModel(r, loadClassifier(dir / "b.yml"));
}

TEST(SvmClassifier, RefusesFeaturesItWasNotTrainedFor) {
  const auto train = blobs(2, 10, 4, 4.0, 1);
  const SvmClassifier m = trainClassifier(train, smallGrid(), "t.csv");
  EXPECT_NO_THROW(m.checkCompatible(train, "t.csv"));
  auto other = blobs(2, 5, 4, 4.0, 1, "vfh");
  EXPECT_THROW(m.checkCompatible(other, "o.csv"), io::InputError);
  other = blobs(2, 5, 5, 4.0, 1);
  EXPECT_THROW(m.checkCompatible(other, "o.csv"), io::InputError);
  other = blobs(2, 5, 4, 4.0, 1);
  other.parameters["normal_radius"] = 0.03;
  try {
    m.checkCompatible(other, "o.csv");
    ADD_FAILURE() << "accepted other parameters";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("o.csv"), std::string::npos) << e.what();
  }
}

TEST(SvmClassifier, RefusesBadTrainingSets) {
  auto t = blobs(2, 10, 4, 4.0, 1);
  TrainOptions o = smallGrid();
  o.expect_descriptor = "color-cvfh";
  EXPECT_THROW(trainClassifier(t, o, "t.csv"), io::InputError);
  o = smallGrid();
  o.expect_dimension = 500;
  EXPECT_THROW(trainClassifier(t, o, "t.csv"), io::InputError);
  o = smallGrid();
  o.expect_parameters = nlohmann::json{{"normal_radius", 0.05}};
  EXPECT_THROW(trainClassifier(t, o, "t.csv"), io::InputError);
  o = smallGrid();
  o.folds = 11;  // more folds than rows per class
  EXPECT_THROW(trainClassifier(t, o, "t.csv"), io::InputError);
  t.labels[3] = "";
  EXPECT_THROW(trainClassifier(t, smallGrid(), "t.csv"), io::InputError);
  const auto one = blobs(1, 10, 4, 4.0, 1);
  EXPECT_THROW(trainClassifier(one, smallGrid(), "t.csv"), io::InputError);
}

TEST(SvmClassifier, ClassWeightsBalanceAnUnbalancedSet) {
  // Table II's shape: 100, 100, 100 and 45 rows; weights n / (K n_c).
  io::FeatureTable t;
  const int sizes[] = {100, 100, 100, 45};
  for (int c = 0; c < 4; ++c) {
    const auto part = blobs(1, sizes[c], 4, 0.0, 20 + c);
    for (std::size_t i = 0; i < part.rows(); ++i)
      t.addRow(part.ids[i], "k" + std::to_string(c), std::vector<float>(part.row(i), part.row(i) + 4));
  }
  t.descriptor = "cvfh";
  // Make the classes separable along bins 1-3 so the fit is quick.
  for (std::size_t i = 0; i < t.rows(); ++i) t.values[i * 4 + 1 + (t.labels[i][1] - '0') % 3] += 5 * (1 + (t.labels[i][1] == '3'));
  TrainOptions o = smallGrid();
  o.c_grid = {1};
  o.gamma_grid = {1};
  const SvmClassifier m = trainClassifier(t, o, "t.csv");
  ASSERT_EQ(m.class_weights.size(), 4u);
  EXPECT_DOUBLE_EQ(m.class_weights[0], 345.0 / (4 * 100));
  EXPECT_DOUBLE_EQ(m.class_weights[3], 345.0 / (4 * 45));
  o.class_weights = ClassWeights::None;
  EXPECT_TRUE(trainClassifier(t, o, "t.csv").class_weights.empty());
}

TEST(SvmClassifier, DamagedModelFileIsAnInputError) {
  test::ScratchDir dir;
  test::writeText(dir / "m.yml", "%YAML:1.0\n---\nfoo: 1\n");
  EXPECT_THROW(loadClassifier(dir / "m.yml"), io::InputError);
  test::writeText(dir / "n.yml", "not yaml: [");
  EXPECT_THROW(loadClassifier(dir / "n.yml"), io::InputError);
  EXPECT_THROW(loadClassifier(dir / "absent.yml"), io::InputError);
  try {  // found by hand: a folder given as the model said "does not exist"
    loadClassifier(dir.path());
    ADD_FAILURE() << "a folder loaded as a model";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is not a file"), std::string::npos) << e.what();
  }
}

// A model file carries "content_checksum: fnv1a64:<16 hex>", the FNV-1a of the whole text with
// those digits read as zeros (docs/learn.md). Re-stamping a damaged text imitates a file forged
// by hand, which is the only way damage can get past the checksum to OpenCV's parser.
std::string restamped(std::string text) {
  const std::size_t at = text.rfind("fnv1a64:") + 8;
  text.replace(at, 16, "0000000000000000");
  text.replace(at, 16, io::hex64(io::fnv1a64(text.data(), text.size())));
  return text;
}

// Made again with each model format: descriptor "t", 2 bins, rows a1-a4 of class a at (0, 0),
// (0.1, 0), (0, 0.1), (0.1, 0.1) and b1-b4 of class b at the same + (1, 1), then
// `ccvfh-train f.csv --folds 2 --c-grid 1 --gamma-grid 0.5,1 --output tiny.yml`.
const std::string kTinyModel = std::string(CCVFH_SOURCE_DIR) + "/fuzz/corpus/model/tiny.yml";

TEST(SvmClassifier, AnyChangedByteIsAChecksumMismatch) {
  test::ScratchDir dir;
  const std::string good = test::readText(kTinyModel);
  EXPECT_NO_THROW(loadClassifier(kTinyModel));
  EXPECT_EQ(restamped(good), good);
  for (const std::size_t at : {std::size_t{0}, good.size() / 3, good.find("sv_count: 6") + 10, good.size() - 3}) {
    std::string bad = good;
    bad[at] = bad[at] == '7' ? '8' : '7';
    test::writeText(dir / "d.yml", bad);
    try {
      loadClassifier(dir / "d.yml");
      ADD_FAILURE() << "byte " << at << " changed, yet the model loaded";
    } catch (const io::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("checksum"), std::string::npos) << e.what();
    }
  }
  test::writeText(dir / "cut.yml", good.substr(0, good.size() / 2));  // truncated: no checksum left
  EXPECT_THROW(loadClassifier(dir / "cut.yml"), io::InputError);
}

// Regressions found by fuzz/model_fuzz.cpp before the checksum existed: OpenCV trusts the counts
// and sizes it reads, so a damaged count once made ccvfh-eval allocate 24 GB, and a mangled node
// made OpenCV throw std::length_error / cv::Exception past our checks. Still refused when the
// checksum is forged.
TEST(SvmClassifier, DamagedCountsAndSizesAreInputErrorsNotAllocations) {
  test::ScratchDir dir;
  const std::string good = test::readText(kTinyModel);
  ASSERT_NE(good.find("sv_count: 6"), std::string::npos);
  const std::pair<const char*, const char*> damage[] = {
      {"sv_count: 6", "sv_count: ]6"},        {"sv_count: 6", "sv_count: 2000000000"},
      {"sv_total: 6", "sv_total: -1"},        {"rows: 2", "rows: 2000000000"},
      {"opencv_ml_svm:", "opencv_ml_svm: 3\nx:"}};
  for (const auto& [from, to] : damage) {
    std::string bad = good;
    bad.replace(bad.find(from), std::string(from).size(), to);
    test::writeText(dir / "d.yml", restamped(bad));
    EXPECT_THROW(loadClassifier(dir / "d.yml"), io::InputError) << to;
  }
  std::string nul = good;  // NUL bytes once made OpenCV's parser loop forever
  nul[8] = '\0';
  nul[20] = '\0';
  test::writeText(dir / "nul.yml", restamped(nul));
  EXPECT_THROW(loadClassifier(dir / "nul.yml"), io::InputError);
}

}  // namespace
}  // namespace ccvfh::learn

namespace ccvfh::learn {
namespace column_weights_test {  // named: the unity build puts this file beside grid_cells_test

TEST(ColumnWeights, ParseRangesAndSingleColumns) {
  const ColumnWeight r = parseColumnWeight("0:191=0.5");
  EXPECT_EQ(r.first, 0u);
  EXPECT_EQ(r.last, 191u);
  EXPECT_DOUBLE_EQ(r.weight, 0.5);
  const ColumnWeight one = parseColumnWeight("7=2");
  EXPECT_EQ(one.first, 7u);
  EXPECT_EQ(one.last, 7u);
  for (const char* bad : {"", "0:191", "=1", "a:b=1", "0:1=x", "-1:3=1", "0:3=1x", "0:3:5=1", "+2=1"})
    EXPECT_THROW(parseColumnWeight(bad), io::InputError) << bad;
  TrainOptions o;
  o.column_weights = {{5, 3, 1.0}};
  EXPECT_THROW(o.check(), io::InputError);  // a range backwards
  o.column_weights = {{0, 3, 0.0}};
  EXPECT_THROW(o.check(), io::InputError);
  o.column_weights = {{0, 3, std::nan("")}};
  EXPECT_THROW(o.check(), io::InputError);
}

TEST(ColumnWeights, ScaleTheStandardisedColumnsOfTheModel) {
  const auto train = testing::blobs(3, 30, 6, 6.0, 1);
  TrainOptions o;
  o.c_grid = {1, 10};
  o.gamma_grid = {0.5, 1};
  o.seed = 5;
  const SvmClassifier plain = trainClassifier(train, o, "train.csv");
  o.column_weights = {{1, 2, 0.25}, {4, 4, 3.0}};
  const SvmClassifier weighted = trainClassifier(train, o, "train.csv");
  for (std::size_t c = 0; c < 6; ++c) {
    const double w = c == 1 || c == 2 ? 0.25 : c == 4 ? 3.0 : 1.0;
    EXPECT_DOUBLE_EQ(weighted.scaling.scale[c], w * plain.scaling.scale[c]) << c;
    EXPECT_DOUBLE_EQ(weighted.scaling.mean[c], plain.scaling.mean[c]) << c;
  }
  // Weights of 1 are no weights: the same model.
  o.column_weights = {{0, 5, 1.0}};
  const SvmClassifier ones = trainClassifier(train, o, "train.csv");
  EXPECT_EQ(ones.scaling.scale, plain.scaling.scale);
  EXPECT_EQ(ones.c, plain.c);
  EXPECT_EQ(ones.gamma, plain.gamma);
  // Cell parts scored with other weights are not this fit's: the settings say so, and say nothing
  // when no weight is given (parts made before the option read as they did).
  TrainOptions none = o;
  none.column_weights.clear();
  EXPECT_FALSE(gridSettings(train, none).contains("column_weights"));
  o.column_weights = {{1, 2, 0.25}};
  EXPECT_NE(gridSettings(train, o), gridSettings(train, none));
  // A column beyond the table names the file.
  o.column_weights = {{0, 6, 2.0}};
  try {
    trainClassifier(train, o, "train.csv");
    ADD_FAILURE() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("train.csv"), std::string::npos) << e.what();
  }
}

}  // namespace column_weights_test
}  // namespace ccvfh::learn
