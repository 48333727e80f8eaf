#pragma once
// One-against-all scores of a multi-class classifier, exactly the seed paper's equations 5-8:
//   recall = TP/(TP+FN), precision = TP/(TP+FP), accuracy = (TP+TN)/(TP+TN+FP+FN),
//   F1 = 2 precision recall / (precision + recall).
// A 0/0 ratio is reported as 0 and its name listed in `undefined` (never NaN in a file).
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ccvfh::evaluate {

// num / den, or 0 with `name` appended to `undefined` when den is 0.
double ratioOrZero(std::size_t num, std::size_t den, const char* name, std::vector<std::string>& undefined);

struct ClassScores {
  std::string name;
  bool in_model = true;  // false: a test label the model does not know (always wrong, see below)
  std::size_t tp = 0, fp = 0, tn = 0, fn = 0;
  std::size_t rejected = 0;  // rows of this class called unknown (part of fn)
  double recall = 0, precision = 0, accuracy = 0, f1 = 0;
  std::vector<std::string> undefined;  // "recall", "precision", "f1" when their ratio was 0/0
};

struct MacroScores {
  double recall = 0, precision = 0, accuracy = 0, f1 = 0;
  std::size_t classes = 0;  // classes averaged: those with a true or a predicted row
};

struct ClassificationMetrics {
  std::vector<std::string> classes;                  // model classes, then unknown test labels (sorted)
  std::vector<std::vector<std::size_t>> confusion;   // [true][predicted], class order
  std::vector<ClassScores> per_class;
  MacroScores macro;
  double overall_accuracy = 0;  // trace / samples
  std::size_t samples = 0;
};

// `truth` and `predicted` hold one class name per labelled row. Predictions are always model
// classes. A true label outside the model's classes is kept as its own class (appended, sorted):
// its rows count as false negatives of that class and false positives of whatever was predicted,
// so they lower the overall accuracy instead of disappearing. A prediction io::kUnknownLabel is a
// rejection, no class: a false negative of the true class and nobody's false positive, outside
// the confusion matrix. Throws std::logic_error on any other prediction outside `model_classes` or on sizes
// that differ.
ClassificationMetrics scoreClassification(const std::vector<std::string>& model_classes,
                                          const std::vector<std::string>& truth,
                                          const std::vector<std::string>& predicted);

nlohmann::json toJson(const ClassificationMetrics& m);

// "cereal_box" -> "Cereal box": the paper's row names ("Cereal box vs. all").
std::string displayClassName(const std::string& name);
// "Cereal box" / "cereal-box" / "cereal_box" -> "cereal_box": how classes are matched across files.
std::string classKey(const std::string& name);

// table.md: the paper's layout for one descriptor (Recall | Precision | Accuracy | F1-score per
// "X vs. all" row) followed by the confusion matrix.
std::string paperStyleTable(const ClassificationMetrics& m, const std::string& descriptor);

// "71.43%" / "100%" and "0.78" / "1", as the paper prints them; an imperfect score that two
// decimals would round to 100.00% / 1.00 gets more decimals ("99.996%", "0.998").
std::string formatPercent(double fraction);
std::string formatF1(double f1);

}  // namespace ccvfh::evaluate
