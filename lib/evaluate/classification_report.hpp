#pragma once
// The files `ccvfh-eval classify` writes: predictions.csv, metrics.json, table.md, confusion.png.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evaluate/classification_metrics.hpp"
#include "io/raster_image.hpp"

namespace ccvfh::evaluate {

// Which file an output was computed from: path, size and the 64-bit FNV-1a hash of the content
// (io/content_hash.hpp).
nlohmann::json fileIdentity(const std::filesystem::path& path);
// The same from a size and hash already known (learn::SvmClassifier::file_fnv1a64).
nlohmann::json fileIdentity(const std::filesystem::path& path, std::uintmax_t size, std::uint64_t fnv1a64);

struct PredictionRow {
  std::string id, label, predicted;
  double score = 0;
  // The SVM's class, also when `predicted` is unknown (rejected by the score, or the background
  // class): what a lower threshold on the score would give.
  std::string svm_class;
};

struct ClassifyReport {
  std::string descriptor;
  std::size_t dimension = 0;
  std::vector<std::string> model_classes;
  std::vector<PredictionRow> rows;
  nlohmann::json inputs = nlohmann::json::object();  // {"model": fileIdentity, "features": ...}
  nlohmann::json model_summary = nlohmann::json::object();  // kernel, C, gamma, cv score
};

// Scores the labelled rows (empty label: prediction only; io::kUnknownLabel: a background row, no
// class to score; ccvfh-eval end-to-end counts it). Returns nullopt when no row is labelled.
std::optional<ClassificationMetrics> scoreReport(const ClassifyReport& r);

// id,label,predicted,score,svm_class
std::string predictionsCsv(const ClassifyReport& r);
nlohmann::json metricsJson(const ClassifyReport& r, const ClassificationMetrics& m);

// Confusion matrix as an image: one cell per (true, predicted) pair shaded by the row share,
// counts written in the cells, class names on both axes.
io::RasterImage drawConfusionMatrix(const ClassificationMetrics& m, const std::string& title);  // through the drawing module

// Writes predictions.csv always; metrics.json, table.md and confusion.png when `metrics` is set.
// Every file is written atomically.
void writeClassifyOutputs(const std::filesystem::path& dir, const ClassifyReport& r,
                          const std::optional<ClassificationMetrics>& metrics);

}  // namespace ccvfh::evaluate
