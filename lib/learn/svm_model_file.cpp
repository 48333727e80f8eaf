// model.yml: OpenCV's own SVM node ("opencv_ml_svm", as SVM::save writes it) next to a "ccvfh"
// node with everything needed to refuse wrong features and to reproduce the training, and a
// checksum of the whole text as the ccvfh node's last key.
#include <algorithm>
#include <cctype>
#include <fstream>
#include <optional>
#include <opencv2/core.hpp>

#include "io/atomic_file.hpp"
#include "io/content_hash.hpp"
#include "io/input_error.hpp"
#include "io/mapped_file.hpp"
#include "learn/svm_classifier.hpp"
#include "learn/svm_model_cache.hpp"

namespace ccvfh::learn {
namespace fs = std::filesystem;
namespace {

const char* const kFormat = "ccvfh-model/3";
const std::string kJsonPrefix = "json:";
// The checksum is FNV-1a over the file's bytes with its own 16 hex digits read as zeros, so it
// is written in place after FileStorage has produced the text.
const std::string kChecksumKey = "content_checksum";
const std::string kChecksumPrefix = "fnv1a64:";
const std::string kChecksumPlaceholder = "0000000000000000";

bool isJson(const fs::path& p) {
  std::string ext = p.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".json";
}

template <typename T>
void writeSeq(cv::FileStorage& f, const char* key, const std::vector<T>& v) {
  f << key << "[";
  for (const T& x : v) f << x;
  f << "]";
}

template <typename T>
T need(const cv::FileNode& parent, const char* key, const fs::path& file) {
  const cv::FileNode n = parent[key];
  if (n.empty() || n.isNone())
    throw io::InputError(file, std::string("ccvfh/") + key + " is missing", "re-train the model with ccvfh-train");
  T v{};
  n >> v;
  return v;
}

std::vector<double> readDoubles(const cv::FileNode& n) {
  std::vector<double> v;
  for (const auto& x : n) v.push_back(static_cast<double>(x));
  return v;
}

}  // namespace

void saveClassifier(const fs::path& path, const SvmClassifier& m) {
  // In memory first, then one atomic write: FileStorage picks the format from the name, and the
  // temporary name of io::writeAtomicVia would lose the extension.
  // Number arrays as base64 (FileStorage's own encoding, read back transparently): a Color-CVFH
  // model with its novelty rows is about 300,000 numbers, a third of the text and of the parse
  // time that every ccvfh-eval classify pays at start-up.
  cv::FileStorage f(isJson(path) ? ".json" : ".yml",
                    cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::BASE64 |
                        (isJson(path) ? cv::FileStorage::FORMAT_JSON : cv::FileStorage::FORMAT_YAML));
  f << "opencv_ml_svm" << "{";
  m.svm->write(f);
  f << "}";
  f << "ccvfh" << "{";
  f << "format" << kFormat;
  f << "descriptor" << m.descriptor;
  f << "dimension" << static_cast<int>(m.dimension);
  // JSON text behind a prefix: FileStorage reads a string that starts with '{' as a map opener.
  f << "parameters" << std::string(kJsonPrefix) + m.parameters.dump();
  writeSeq(f, "classes", m.classes);
  std::vector<int> counts(m.class_counts.begin(), m.class_counts.end());
  writeSeq(f, "class_counts", counts);
  f << "scaling" << "{" << "method" << "standardise";
  writeSeq(f, "mean", m.scaling.mean);
  writeSeq(f, "scale", m.scaling.scale);
  f << "}";
  f << "kernel" << kernelName(m.kernel);
  f << "C" << m.c;
  f << "gamma" << m.gamma;
  f << "class_weights" << "{" << "mode" << m.class_weights_mode;
  writeSeq(f, "weights", m.class_weights);
  f << "}";
  const CrossValidation& cvr = m.cross_validation;
  f << "cross_validation" << "{";
  f << "folds" << cvr.folds;
  f << "seed" << std::to_string(cvr.seed);  // a string: FileStorage has no 64-bit integers
  f << "score" << cvr.score;
  f << "chosen" << static_cast<int>(cvr.chosen);
  f << "grid" << "[";
  for (const GridPoint& p : cvr.grid) {
    f << "{" << "C" << p.c << "gamma" << p.gamma << "gamma_factor" << p.gamma_factor;
    writeSeq(f, "fold_scores", p.fold_scores);
    f << "mean_score" << p.mean_score << "}";
  }
  f << "]";
  f << "}";
  f << "novelty" << "{";
  f << "neighbours" << m.novelty.neighbours;
  f << "scaling" << "{" << "method" << "standardise";
  writeSeq(f, "mean", m.novelty.scaling.mean);
  writeSeq(f, "scale", m.novelty.scaling.scale);
  f << "}";
  f << "reject_below" << m.reject_below;
  f << "classes" << "[";
  for (const ClassNovelty& n : m.novelty.classes) {
    f << "{" << "reference"
      << cv::Mat(static_cast<int>(n.rows), static_cast<int>(m.dimension), CV_32F, const_cast<float*>(n.reference.data()));
    writeSeq(f, "calibration", n.calibration);
    f << "}";
  }
  f << "]";
  f << "}";
  f << kChecksumKey.c_str() << kChecksumPrefix + kChecksumPlaceholder;
  f << "}";
  std::string text = f.releaseAndGetString();
  const std::size_t at = text.rfind(kChecksumPrefix + kChecksumPlaceholder) + kChecksumPrefix.size();
  text.replace(at, kChecksumPlaceholder.size(), io::hex64(io::fnv1a64(text.data(), text.size())));
  // The cache first: if the model's write fails, the cache names another text and is ignored.
  io::writeFileAtomic(modelCachePath(path), modelCacheBytes(m, text.size(), io::fnv1a64(text.data(), text.size())));
  io::writeFileAtomic(path, text);
}

namespace {

// OpenCV allocates whatever a matrix header claims (rows x cols) before it reads the data, so
// a damaged "rows: 2000000000" costs gigabytes before the parse fails (found by
// fuzz/model_fuzz.cpp). Every matrix node must hold as many data values as its header claims.
void checkMatrices(const cv::FileNode& n, const fs::path& path, int depth = 0) {
  if (depth > 64) throw io::InputError(path, "is nested too deeply", "the model file is damaged; re-train it");
  if (n.isMap() && !n["rows"].empty() && !n["cols"].empty()) {
    const cv::FileNode rows = n["rows"], cols = n["cols"], data = n["data"];
    if (!rows.isInt() || !cols.isInt() || static_cast<int>(rows) < 0 || static_cast<int>(cols) < 0 ||
        (!data.empty() && !data.isSeq()))
      throw io::InputError(path, "holds a matrix with a damaged header", "the model file is damaged; re-train it");
    const long long claimed = static_cast<long long>(static_cast<int>(rows)) * static_cast<int>(cols);
    if (claimed > static_cast<long long>(data.empty() ? 0 : data.size()))
      throw io::InputError(path, "holds a matrix whose header claims more values than it stores",
                           "the model file is damaged; re-train it");
    return;  // its data are numbers: walking each of them took a tenth of ccvfh-eval's start on a scenes model
  }
  if (n.isMap() || n.isSeq())
    for (const auto& child : n) checkMatrices(child, path, depth + 1);
}

// OpenCV's SVM::read sizes its buffers from sv_total / sv_count without checking them: a
// damaged count made ccvfh-eval allocate 24 GB (found by fuzz/model_fuzz.cpp). Check the counts
// against each other before handing the node to OpenCV.
void checkSvmNode(const cv::FileNode& svm, const fs::path& path) {
  auto bad = [&](const std::string& what) {
    throw io::InputError(path, "opencv_ml_svm/" + what, "the model file is damaged; re-train it with ccvfh-train");
  };
  auto count = [&](const cv::FileNode& n, const char* key, int lo, int hi) {
    if (!n[key].isInt()) bad(std::string(key) + " is not an integer");
    const int v = static_cast<int>(n[key]);
    if (v < lo || v > hi) bad(std::string(key) + " is out of range");
    return v;
  };
  if (!svm.isMap()) bad("is missing");
  count(svm, "var_count", 1, 1 << 20);
  const int classes = count(svm, "class_count", 2, 1 << 16);
  const int sv_total = count(svm, "sv_total", 1, 1 << 24);
  const cv::FileNode dfs = svm["decision_functions"];
  if (!dfs.isSeq() || static_cast<int>(dfs.size()) != classes * (classes - 1) / 2)
    bad("decision_functions does not hold one function per class pair");
  for (const auto& df : dfs) {
    if (!df.isMap()) bad("decision_functions holds a non-map");
    const int n = count(df, "sv_count", 1, sv_total);
    if (!df["alpha"].isSeq() || static_cast<int>(df["alpha"].size()) != n) bad("alpha does not hold sv_count values");
    if (!df["index"].empty() && (!df["index"].isSeq() || static_cast<int>(df["index"].size()) != n))
      bad("index does not hold sv_count values");
  }
}

// OpenCV 4.6's YAML/JSON parser trusts its input: fuzzing found NUL bytes and mangled
// indentation that make it loop forever, besides gigabyte allocations and stray exceptions.
// A model is a file ccvfh-train wrote, so any damage shows as a checksum mismatch, and the
// damaged text never reaches OpenCV's parser. The node checks below remain for files whose
// checksum was forged by hand.
// Returns the FNV-1a of the whole text, which shares all but its last few bytes with the checksum's.
std::uint64_t checkChecksum(std::string_view text, const fs::path& path) {
  const std::string redo = "the model file is damaged or was edited; re-train it with ccvfh-train";
  // A branch-free pass first (the compiler vectorises it); the byte is looked for only when there is one.
  auto control = [](char ch) {
    const auto c = static_cast<unsigned char>(ch);
    return c < 0x20 && c != '\n' && c != '\r' && c != '\t';
  };
  bool any = false;
  for (const char ch : text) any |= control(ch);
  if (any) {
    const auto c = static_cast<unsigned char>(*std::find_if(text.begin(), text.end(), control));
    throw io::InputError(path, "is not a text file (control byte " + std::to_string(c) + ")", redo);
  }
  const std::size_t key = text.rfind(kChecksumKey);
  const std::size_t value = key == std::string::npos ? key : text.find(kChecksumPrefix, key);
  if (value == std::string::npos || value - key > kChecksumKey.size() + 8 ||
      value + kChecksumPrefix.size() + kChecksumPlaceholder.size() > text.size())
    throw io::InputError(path, "has no ccvfh/" + kChecksumKey + " (not written by this ccvfh-train, or damaged)", redo);
  // The hash of the text with the stored digits read as the placeholder, in three pieces.
  const std::size_t digits = value + kChecksumPrefix.size(), after = digits + kChecksumPlaceholder.size();
  const std::uint64_t prefix = io::fnv1a64(text.data(), digits);
  std::uint64_t h = io::fnv1a64(kChecksumPlaceholder.data(), kChecksumPlaceholder.size(), prefix);
  h = io::fnv1a64(text.data() + after, text.size() - after, h);
  if (text.compare(digits, kChecksumPlaceholder.size(), io::hex64(h)) != 0)
    throw io::InputError(path, "does not match its checksum (ccvfh/" + kChecksumKey + ")", redo);
  return io::fnv1a64(text.data() + digits, text.size() - digits, prefix);
}

// The cache beside the model, when there is a sound one of this very text (svm_model_cache.hpp).
std::optional<SvmClassifier> readCache(const fs::path& path, std::uint64_t size, std::uint64_t hash) {
  const fs::path cache = modelCachePath(path);
  std::error_code ec;
  if (!fs::is_regular_file(cache, ec)) return std::nullopt;
  try {
    const io::MappedFile bytes(cache, "model cache");
    return parseModelCache(bytes.bytes(), size, hash);
  } catch (const io::InputError&) {
    return std::nullopt;
  }
}

SvmClassifier readClassifierFile(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw io::InputError(path, "does not exist", "train one with ccvfh-train");
  if (!fs::is_regular_file(path, ec)) throw io::InputError(path, "is not a file", "give the model file, not a folder");
  const io::MappedFile file(path, "model file");
  const std::string_view text = file.bytes();
  const std::uint64_t file_hash = checkChecksum(text, path);
  if (std::optional<SvmClassifier> cached = readCache(path, text.size(), file_hash)) {
    cached->file_size = text.size();
    cached->file_fnv1a64 = file_hash;
    return std::move(*cached);
  }
  cv::FileStorage f;
  // OpenCV's parser throws cv::Exception on most damage, but std::length_error / bad_alloc on some
  // (found by fuzz/model_fuzz.cpp: a mangled string length), so everything is caught here.
  try {
    f.open(std::string(text), cv::FileStorage::READ | cv::FileStorage::MEMORY);
  } catch (const std::exception&) {
    throw io::InputError(path, "is not a readable OpenCV YAML/JSON file", "train one with ccvfh-train");
  }
  if (!f.isOpened()) throw io::InputError(path, "is not a readable OpenCV YAML/JSON file", "train one with ccvfh-train");
  const cv::FileNode c = f["ccvfh"];
  if (c.empty() || c.isNone()) throw io::InputError(path, "has no ccvfh node", "it is not a model written by ccvfh-train");
  if (need<std::string>(c, "format", path) != kFormat)
    throw io::InputError(path, "is not a " + std::string(kFormat) + " model", "re-train it with this ccvfh-train");
  SvmClassifier m;
  // Whatever OpenCV or the JSON parser throws below is a damaged file: loadClassifier says so.
  m.descriptor = need<std::string>(c, "descriptor", path);
  m.dimension = static_cast<std::size_t>(need<int>(c, "dimension", path));
  const std::string params = need<std::string>(c, "parameters", path);
  if (params.rfind(kJsonPrefix, 0) != 0) throw io::InputError(path, "ccvfh/parameters is not JSON", "re-train the model");
  m.parameters = nlohmann::json::parse(params.substr(kJsonPrefix.size()));
  for (const auto& n : c["classes"]) m.classes.push_back(static_cast<std::string>(n));
  for (const auto& n : c["class_counts"]) m.class_counts.push_back(static_cast<std::size_t>(static_cast<int>(n)));
  m.scaling.mean = readDoubles(c["scaling"]["mean"]);
  m.scaling.scale = readDoubles(c["scaling"]["scale"]);
  m.kernel = parseKernel(need<std::string>(c, "kernel", path));
  m.c = need<double>(c, "C", path);
  m.gamma = need<double>(c, "gamma", path);
  m.class_weights_mode = static_cast<std::string>(c["class_weights"]["mode"]);
  m.class_weights = readDoubles(c["class_weights"]["weights"]);
  const cv::FileNode v = c["cross_validation"];
  m.cross_validation.folds = need<int>(v, "folds", path);
  m.cross_validation.seed = std::stoull(need<std::string>(v, "seed", path));
  m.cross_validation.score = need<std::string>(v, "score", path);
  m.cross_validation.chosen = static_cast<std::size_t>(need<int>(v, "chosen", path));
  for (const auto& g : v["grid"]) {
    GridPoint p;
    p.c = static_cast<double>(g["C"]);
    p.gamma = static_cast<double>(g["gamma"]);
    p.gamma_factor = static_cast<double>(g["gamma_factor"]);
    p.fold_scores = readDoubles(g["fold_scores"]);
    p.mean_score = static_cast<double>(g["mean_score"]);
    m.cross_validation.grid.push_back(p);
  }
  const cv::FileNode nov = c["novelty"];
  checkMatrices(nov, path);
  m.novelty.dimension = m.dimension;
  m.novelty.neighbours = need<int>(nov, "neighbours", path);
  m.novelty.scaling.mean = readDoubles(nov["scaling"]["mean"]);
  m.novelty.scaling.scale = readDoubles(nov["scaling"]["scale"]);
  m.reject_below = need<double>(nov, "reject_below", path);
  for (const auto& n : nov["classes"]) {
    ClassNovelty cn;
    cv::Mat ref;
    n["reference"] >> ref;
    if (ref.type() != CV_32F || ref.cols != static_cast<int>(m.dimension) || ref.rows < 1)
      throw io::InputError(path, "ccvfh/novelty holds a reference that is not rows of the model's dimension",
                           "re-train the model with ccvfh-train");
    cn.rows = static_cast<std::size_t>(ref.rows);
    cn.reference.assign(ref.ptr<float>(0), ref.ptr<float>(0) + ref.total());
    cn.calibration = readDoubles(n["calibration"]);
    if (cn.calibration.empty() || !std::is_sorted(cn.calibration.begin(), cn.calibration.end()))
      throw io::InputError(path, "ccvfh/novelty holds a calibration that is empty or unsorted",
                           "re-train the model with ccvfh-train");
    fitTail(cn);
    m.novelty.classes.push_back(std::move(cn));
  }
  if (m.novelty.neighbours < 1 || m.novelty.classes.size() != m.classes.size() ||
      m.novelty.scaling.mean.size() != m.dimension || m.novelty.scaling.scale.size() != m.dimension)
    throw io::InputError(path, "ccvfh/novelty does not hold one class per model class",
                         "re-train the model with ccvfh-train");
  checkSvmNode(f["opencv_ml_svm"], path);
  checkMatrices(f["opencv_ml_svm"], path);
  m.svm = cv::Algorithm::read<cv::ml::SVM>(f["opencv_ml_svm"]);
  if (m.svm && m.svm->isTrained()) m.decision = decisionOf(*m.svm, static_cast<int>(m.classes.size()));
  if (!m.svm || !m.svm->isTrained() || m.svm->getVarCount() != static_cast<int>(m.dimension) ||
      m.classes.size() < 2 || m.scaling.mean.size() != m.dimension || m.scaling.scale.size() != m.dimension ||
      m.class_counts.size() != m.classes.size() || !m.decision.consistent() || m.decision.dimension != m.dimension)
    throw io::InputError(path, "is inconsistent (SVM, classes and scaling disagree on the dimension or class count)",
                         "re-train the model with ccvfh-train");
  m.file_size = text.size();
  m.file_fnv1a64 = file_hash;
  return m;
}

}  // namespace

SvmClassifier loadClassifier(const fs::path& path) {
  // OpenCV's FileNode accessors assert (cv::Exception) on a node of the wrong kind anywhere in a
  // damaged file; whatever escapes the checks above is still a damaged file, not our bug.
  try {
    return readClassifierFile(path);
  } catch (const io::InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw io::InputError(path, std::string("is damaged (") + e.what() + ")", "re-train the model with ccvfh-train");
  }
}

}  // namespace ccvfh::learn
