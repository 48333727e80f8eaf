#include "evaluate/classification_metrics.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>
#include <stdexcept>

#include "io/feature_table.hpp"

namespace ccvfh::evaluate {

double ratioOrZero(std::size_t num, std::size_t den, const char* name, std::vector<std::string>& undefined) {
  if (den == 0) {
    undefined.push_back(name);
    return 0.0;
  }
  return static_cast<double>(num) / static_cast<double>(den);
}

ClassificationMetrics scoreClassification(const std::vector<std::string>& model_classes,
                                          const std::vector<std::string>& truth,
                                          const std::vector<std::string>& predicted) {
  if (truth.size() != predicted.size()) throw std::logic_error("scoreClassification: sizes differ");
  ClassificationMetrics m;
  m.classes = model_classes;
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < model_classes.size(); ++i) index.emplace(model_classes[i], i);
  std::set<std::string> unknown;
  for (const auto& t : truth)
    if (!index.count(t)) unknown.insert(t);
  for (const auto& u : unknown) {
    index.emplace(u, m.classes.size());
    m.classes.push_back(u);
  }
  const std::size_t k = m.classes.size();
  m.confusion.assign(k, std::vector<std::size_t>(k, 0));
  std::vector<std::size_t> rejected(k, 0);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (predicted[i] == io::kUnknownLabel) {
      ++rejected[index.at(truth[i])];
      continue;
    }
    const auto p = index.find(predicted[i]);
    if (p == index.end() || p->second >= model_classes.size())
      throw std::logic_error("scoreClassification: prediction \"" + predicted[i] + "\" is not a model class");
    ++m.confusion[index.at(truth[i])][p->second];
  }
  m.samples = truth.size();
  std::size_t trace = 0;
  for (std::size_t c = 0; c < k; ++c) {
    ClassScores s;
    s.name = m.classes[c];
    s.in_model = c < model_classes.size();
    std::size_t row = s.rejected = rejected[c], col = 0;
    for (std::size_t j = 0; j < k; ++j) {
      row += m.confusion[c][j];
      col += m.confusion[j][c];
    }
    s.tp = m.confusion[c][c];
    s.fn = row - s.tp;
    s.fp = col - s.tp;
    s.tn = m.samples - s.tp - s.fn - s.fp;
    trace += s.tp;
    s.recall = ratioOrZero(s.tp, s.tp + s.fn, "recall", s.undefined);
    s.precision = ratioOrZero(s.tp, s.tp + s.fp, "precision", s.undefined);
    s.accuracy = ratioOrZero(s.tp + s.tn, m.samples, "accuracy", s.undefined);
    if (s.precision + s.recall > 0) {
      s.f1 = 2 * s.precision * s.recall / (s.precision + s.recall);
    } else {
      s.f1 = 0;
      s.undefined.push_back("f1");
    }
    if (row > 0 || col > 0) {
      m.macro.recall += s.recall;
      m.macro.precision += s.precision;
      m.macro.accuracy += s.accuracy;
      m.macro.f1 += s.f1;
      ++m.macro.classes;
    }
    m.per_class.push_back(s);
  }
  if (m.macro.classes > 0) {
    const double n = static_cast<double>(m.macro.classes);
    m.macro.recall /= n;
    m.macro.precision /= n;
    m.macro.accuracy /= n;
    m.macro.f1 /= n;
  }
  m.overall_accuracy = m.samples ? static_cast<double>(trace) / m.samples : 0.0;
  return m;
}

nlohmann::json toJson(const ClassificationMetrics& m) {
  nlohmann::json j;
  j["classes"] = m.classes;
  j["samples"] = m.samples;
  j["confusion"] = {{"rows", "true class"}, {"cols", "predicted class"}, {"matrix", m.confusion}};
  nlohmann::json per = nlohmann::json::array();
  for (const auto& s : m.per_class) {
    per.push_back({{"class", s.name}, {"in_model", s.in_model}, {"tp", s.tp}, {"fp", s.fp}, {"tn", s.tn},
                   {"fn", s.fn}, {"recall", s.recall}, {"precision", s.precision}, {"accuracy", s.accuracy},
                   {"f1", s.f1}, {"undefined", s.undefined}});
    if (s.rejected) per.back()["rejected"] = s.rejected;
  }
  j["per_class"] = per;
  j["macro"] = {{"recall", m.macro.recall}, {"precision", m.macro.precision}, {"accuracy", m.macro.accuracy},
                {"f1", m.macro.f1}, {"classes", m.macro.classes}};
  j["overall_accuracy"] = m.overall_accuracy;
  return j;
}

std::string displayClassName(const std::string& name) {
  std::string s = name;
  for (char& c : s)
    if (c == '_' || c == '-') c = ' ';
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

std::string classKey(const std::string& name) {
  std::string s;
  for (char c : name) {
    if (c == ' ' || c == '-' || c == '_') s += '_';
    else s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return s;
}

std::string formatPercent(double f) {
  if (f >= 1.0) return "100%";
  // Two decimals as the paper; more when that would round an imperfect score up to 100.00%.
  char b[32];
  for (int digits = 2; digits <= 6; ++digits) {
    std::snprintf(b, sizeof b, "%.*f%%", digits, 100.0 * f);
    if (std::strncmp(b, "100.", 4) != 0) break;
  }
  return b;
}

std::string formatF1(double f1) {
  if (f1 >= 1.0) return "1";
  char b[32];
  for (int digits = 2; digits <= 6; ++digits) {
    std::snprintf(b, sizeof b, "%.*f", digits, f1);
    if (std::strncmp(b, "1.", 2) != 0) break;
  }
  return b;
}

std::string paperStyleTable(const ClassificationMetrics& m, const std::string& descriptor) {
  std::string out = "## " + descriptor + "\n\n";
  out += std::to_string(m.samples) + " labelled test rows, overall accuracy " + formatPercent(m.overall_accuracy) +
         ".\n\n";
  out += "| | Recall | Precision | Accuracy | F1-score |\n|---|---|---|---|---|\n";
  for (const auto& s : m.per_class)
    out += "| " + displayClassName(s.name) + " vs. all" + (s.in_model ? "" : " (not a model class)") + " | " +
           formatPercent(s.recall) + " | " + formatPercent(s.precision) + " | " + formatPercent(s.accuracy) + " | " +
           formatF1(s.f1) + " |\n";
  out += "| Macro average | " + formatPercent(m.macro.recall) + " | " + formatPercent(m.macro.precision) + " | " +
         formatPercent(m.macro.accuracy) + " | " + formatF1(m.macro.f1) + " |\n\n";
  out += "Confusion matrix (rows: true class, columns: predicted class)\n\n| true \\ predicted |";
  for (const auto& c : m.classes) out += " " + c + " |";
  out += "\n|---|";
  for (std::size_t i = 0; i < m.classes.size(); ++i) out += "---|";
  out += "\n";
  for (std::size_t r = 0; r < m.classes.size(); ++r) {
    out += "| " + m.classes[r] + " |";
    for (std::size_t c = 0; c < m.classes.size(); ++c) out += " " + std::to_string(m.confusion[r][c]) + " |";
    out += "\n";
  }
  return out;
}

}  // namespace ccvfh::evaluate
