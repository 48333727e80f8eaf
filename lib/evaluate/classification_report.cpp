#include "evaluate/classification_report.hpp"

#include <charconv>
#include <fstream>

#include "io/atomic_file.hpp"
#include "io/content_hash.hpp"
#include "io/csv.hpp"
#include "io/feature_table.hpp"
#include "io/input_error.hpp"
#include "io/json_file.hpp"
#include "io/png_codec.hpp"

namespace ccvfh::evaluate {
namespace fs = std::filesystem;
namespace {

std::string shortest(double v) {
  char b[32];
  auto r = std::to_chars(b, b + sizeof b, v);
  return std::string(b, r.ptr);
}

}  // namespace

nlohmann::json fileIdentity(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw io::InputError(path, "cannot be read", "check the path");
  std::uint64_t h = io::kFnv1a64Basis;
  std::uintmax_t size = 0;
  std::vector<char> buf(1 << 16);
  while (f) {
    f.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    const auto n = static_cast<std::size_t>(f.gcount());
    h = io::fnv1a64(buf.data(), n, h);
    size += n;
  }
  return fileIdentity(path, size, h);
}

nlohmann::json fileIdentity(const fs::path& path, std::uintmax_t size, std::uint64_t fnv1a64) {
  return {{"path", path.string()}, {"size", size}, {"fnv1a64", io::hex64(fnv1a64)}};
}

std::optional<ClassificationMetrics> scoreReport(const ClassifyReport& r) {
  std::vector<std::string> truth, predicted;
  for (const auto& row : r.rows)
    if (!row.label.empty() && row.label != io::kUnknownLabel) {
      truth.push_back(row.label);
      predicted.push_back(row.predicted);
    }
  if (truth.empty()) return std::nullopt;
  return scoreClassification(r.model_classes, truth, predicted);
}

std::string predictionsCsv(const ClassifyReport& r) {
  std::string out = "id,label,predicted,score,svm_class\n";
  for (const auto& row : r.rows)
    out += io::csvField(row.id) + "," + io::csvField(row.label) + "," + io::csvField(row.predicted) + "," +
           shortest(row.score) + "," + io::csvField(row.svm_class) + "\n";
  return out;
}

nlohmann::json metricsJson(const ClassifyReport& r, const ClassificationMetrics& m) {
  nlohmann::json j = toJson(m);
  j["format"] = "ccvfh-metrics/1";
  j["descriptor"] = r.descriptor;
  j["dimension"] = r.dimension;
  j["model_classes"] = r.model_classes;
  std::vector<std::string> unknown(m.classes.begin() + static_cast<std::ptrdiff_t>(r.model_classes.size()),
                                   m.classes.end());
  j["unknown_labels"] = unknown;
  std::size_t unlabelled = 0;
  for (const auto& row : r.rows) unlabelled += row.label.empty();
  j["unlabelled_rows"] = unlabelled;
  j["inputs"] = r.inputs;
  j["model"] = r.model_summary;
  j["definitions"] = "one class against all, the seed paper's eq. 5-8: recall TP/(TP+FN), precision TP/(TP+FP), "
                     "accuracy (TP+TN)/(TP+TN+FP+FN), F1 2PR/(P+R); 0/0 is reported as 0 and listed in undefined";
  return j;
}

void writeClassifyOutputs(const fs::path& dir, const ClassifyReport& r,
                          const std::optional<ClassificationMetrics>& metrics) {
  if (!metrics) {
    io::ensureDirectory(dir);
    io::writeFileAtomic(dir / "predictions.csv", predictionsCsv(r));
    return;
  }
  // Drawn before the folder is made: without the drawing module, nothing is written.
  const io::RasterImage img = drawConfusionMatrix(*metrics, r.descriptor + ": confusion matrix");
  io::ensureDirectory(dir);
  const std::string png = io::encodePng(img);
  // One set: a full disk leaves the previous four files or none, never a mix of two runs.
  // metrics.json last, because the pipeline scripts take it as the sign that the step is done.
  io::writeFilesAtomic({{dir / "predictions.csv", predictionsCsv(r)},
                        {dir / "table.md", "# Classification results\n\n" + paperStyleTable(*metrics, r.descriptor)},
                        {dir / "confusion.png", png},
                        {dir / "metrics.json", io::jsonText(metricsJson(r, *metrics))}});
}

}  // namespace ccvfh::evaluate
