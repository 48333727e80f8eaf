#pragma once
// features.csv and its JSON sidecar (features.csv.json): the file between ccvfh-describe and
// ccvfh-train / ccvfh-eval. Format in ../shared/design/pipeline.md and README.md.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ccvfh::io {

// The label and prediction that mean "no known object": training rows so labelled teach a
// background class, and a classifier that rejects a row predicts it (docs/learn.md, "Unknown").
inline const std::string kUnknownLabel = "unknown";

struct FeatureTable {
  std::string descriptor;          // e.g. "color-cvfh"; columns are <descriptor>_000 ...
  nlohmann::json parameters = nlohmann::json::object();  // everything that changes the numbers
  std::size_t dimension = 0;
  std::vector<std::string> ids;    // file path, or file#object
  std::vector<std::string> labels; // may be empty strings for unlabelled data
  std::vector<float> values;       // row-major, ids.size() x dimension

  std::size_t rows() const { return ids.size(); }
  const float* row(std::size_t i) const { return values.data() + i * dimension; }
  void addRow(std::string id, std::string label, const std::vector<float>& v);
};

// Column name of bin `i`, e.g. color_cvfh_007 (the descriptor name with '-' as '_').
std::string featureColumnName(const std::string& descriptor, std::size_t i);

// The CSV text alone (for --output -, where no sidecar can sit beside it).
std::string featureTableCsv(const FeatureTable& table);

// Writes the CSV and the sidecar atomically. Floats use the shortest text that reads back to the
// same float, so outputs are byte-identical across runs and machines.
void writeFeatureTable(const std::filesystem::path& csv, const FeatureTable& table,
                       const nlohmann::json& extra_sidecar = nlohmann::json::object());

// Several tables that belong together (the two parts of a split): every CSV and sidecar is
// complete before the first rename, so a full disk leaves all of the previous files or none.
struct FeatureTableFile {
  std::filesystem::path csv;
  const FeatureTable* table = nullptr;
  nlohmann::json extra_sidecar = nlohmann::json::object();
};
void writeFeatureTables(const std::vector<FeatureTableFile>& files);

// Reads and validates: header, ragged rows, non-numbers, NaN/inf, and that the sidecar (if
// present) agrees with the header. Throws InputError with the line number.
FeatureTable readFeatureTable(const std::filesystem::path& csv);

// The CSV part alone, from text; `name` is used in error messages (fuzzing, tests).
FeatureTable parseFeatureCsv(const std::string& text, const std::string& name);

}  // namespace ccvfh::io
