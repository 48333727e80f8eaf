#include "evaluate/classification_report.hpp"

#include <charconv>
#include <fstream>

#include <opencv2/imgproc.hpp>

#include "io/atomic_file.hpp"
#include "io/bgr_raster.hpp"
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

cv::Mat drawConfusionMatrix(const ClassificationMetrics& m, const std::string& title) {
  const int k = static_cast<int>(m.classes.size());
  const int cell = 56, left = 150, top = 150, font = cv::FONT_HERSHEY_SIMPLEX;
  cv::Mat img(top + k * cell + 20, left + k * cell + 20, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(img, title, {10, 24}, font, 0.6, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(img, "rows: true, columns: predicted", {10, 46}, font, 0.45, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  for (int r = 0; r < k; ++r) {
    std::size_t row_sum = 0;
    for (int c = 0; c < k; ++c) row_sum += m.confusion[r][c];
    for (int c = 0; c < k; ++c) {
      const double share = row_sum ? double(m.confusion[r][c]) / row_sum : 0.0;
      // White to dark blue by the share of the true class's rows: the diagonal reads as recall.
      const cv::Scalar colour(255 - 100 * share, 255 - 200 * share, 255 - 225 * share);
      const cv::Rect box(left + c * cell, top + r * cell, cell, cell);
      cv::rectangle(img, box, colour, cv::FILLED);
      cv::rectangle(img, box, cv::Scalar(180, 180, 180), 1);
      const std::string text = std::to_string(m.confusion[r][c]);
      int base = 0;
      const cv::Size ts = cv::getTextSize(text, font, 0.45, 1, &base);
      cv::putText(img, text, {box.x + (cell - ts.width) / 2, box.y + (cell + ts.height) / 2}, font, 0.45,
                  share > 0.5 ? cv::Scalar(255, 255, 255) : cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    }
    cv::putText(img, m.classes[r].substr(0, 18), {6, top + r * cell + cell / 2 + 5}, font, 0.42, cv::Scalar(0, 0, 0),
                1, cv::LINE_AA);
  }
  // Column names rotated by drawing them into a strip and transposing it.
  for (int c = 0; c < k; ++c) {
    cv::Mat strip(cell, top - 60, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::putText(strip, m.classes[c].substr(0, 14), {4, cell / 2 + 5}, font, 0.42, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    cv::Mat rotated;
    cv::rotate(strip, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
    rotated.copyTo(img(cv::Rect(left + c * cell, 58, cell, top - 60)));
  }
  return img;
}

void writeClassifyOutputs(const fs::path& dir, const ClassifyReport& r,
                          const std::optional<ClassificationMetrics>& metrics) {
  io::ensureDirectory(dir);
  if (!metrics) {
    io::writeFileAtomic(dir / "predictions.csv", predictionsCsv(r));
    return;
  }
  const cv::Mat img = drawConfusionMatrix(*metrics, r.descriptor + ": confusion matrix");
  const std::string png = io::encodePng(io::rasterFromBgr(img));
  // One set: a full disk leaves the previous four files or none, never a mix of two runs.
  // metrics.json last, because the pipeline scripts take it as the sign that the step is done.
  io::writeFilesAtomic({{dir / "predictions.csv", predictionsCsv(r)},
                        {dir / "table.md", "# Classification results\n\n" + paperStyleTable(*metrics, r.descriptor)},
                        {dir / "confusion.png", png},
                        {dir / "metrics.json", io::jsonText(metricsJson(r, *metrics))}});
}

}  // namespace ccvfh::evaluate
