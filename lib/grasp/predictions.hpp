#pragma once
// predictions.csv from `ccvfh-eval classify`: header id,label,predicted,score (RFC 4180 quoting),
// then svm_class and any further columns, one row per classified object; id is
// "<segments.json input.path>#<object id>".
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ccvfh::grasp {

struct Prediction {
  std::string id, label, predicted;
  std::optional<double> score;  // empty cell: no score
  std::string svm_class;        // the classifier's class before any rejection; empty: no such column
  int line = 0;                 // 1-based line in the file, for messages
};

// Throws InputError naming the file and line: missing/wrong header, ragged rows, empty id or
// predicted class, a score that is not a finite number, duplicate ids.
std::vector<Prediction> readPredictions(const std::filesystem::path& csv);
std::vector<Prediction> parsePredictions(const std::string& text, const std::string& name);

}  // namespace ccvfh::grasp
