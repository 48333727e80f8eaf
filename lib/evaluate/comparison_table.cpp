#include "evaluate/comparison_table.hpp"

#include <algorithm>
#include <charconv>

#include "evaluate/classification_metrics.hpp"
#include "io/input_error.hpp"
#include "io/json_file.hpp"

namespace ccvfh::evaluate {
namespace fs = std::filesystem;
namespace {

Scores4 readScores(const nlohmann::json& j, const fs::path& file) {
  Scores4 s;
  s.recall = io::requireKey<double>(j, "recall", file);
  s.precision = io::requireKey<double>(j, "precision", file);
  s.accuracy = io::requireKey<double>(j, "accuracy", file);
  s.f1 = io::requireKey<double>(j, "f1", file);
  return s;
}

std::string csvNumber(double v) {
  char b[32];
  auto r = std::to_chars(b, b + sizeof b, v);
  return std::string(b, r.ptr);
}

}  // namespace

void ComparisonOptions::check(std::size_t inputs) const {
  if (inputs == 0) throw io::InputError("compare needs at least one METRICS.json");
  if (!names.empty() && names.size() != inputs)
    throw io::InputError("--names has " + std::to_string(names.size()) + " names for " + std::to_string(inputs) +
                         " metrics files");
  if (paper_table && *paper_table != "table1" && *paper_table != "table2")
    throw io::InputError("--paper must be table1 or table2");
}

ComparisonColumn readMetricsColumn(const fs::path& file) {
  const nlohmann::json j = io::readJsonFile(file);
  if (!j.is_object() || j.value("format", "") != "ccvfh-metrics/1")
    throw io::InputError(file, "is not a metrics.json written by ccvfh-eval classify", "pass the classify outputs");
  ComparisonColumn c;
  c.descriptor = io::requireKey<std::string>(j, "descriptor", file);
  c.name = c.descriptor;
  const auto per = io::requireKey<nlohmann::json>(j, "per_class", file);
  if (!per.is_array()) throw io::InputError(file, "per_class is not a list", "the file is damaged");
  for (const auto& row : per) {
    const std::string key = classKey(io::requireKey<std::string>(row, "class", file));
    c.by_class[key] = readScores(row, file);
    c.order.push_back(key);
  }
  return c;
}

PaperTable readPaperTable(const fs::path& file, const std::string& table) {
  const nlohmann::json j = io::readJsonFile(file);
  const auto tables = io::requireKey<nlohmann::json>(j, "tables", file);
  if (!tables.is_object() || !tables.contains(table))
    throw io::InputError(file, "has no table \"" + table + "\"", "use --paper table1 or table2");
  const auto& t = tables[table];
  PaperTable p;
  p.title = io::requireKey<std::string>(t, "title", file);
  for (const auto& d : io::requireKey<nlohmann::json>(t, "descriptors", file)) {
    ComparisonColumn c;
    c.name = "Paper " + io::requireKey<std::string>(d, "name", file);
    c.descriptor = io::requireKey<std::string>(d, "descriptor", file);
    c.published = true;
    p.columns.push_back(c);
  }
  for (const auto& r : io::requireKey<nlohmann::json>(t, "rows", file)) {
    const std::string key = classKey(io::requireKey<std::string>(r, "key", file));
    p.rows.emplace_back(key, io::requireKey<std::string>(r, "class", file));
    for (auto& c : p.columns) c.order.push_back(key);
    const auto values = io::requireKey<nlohmann::json>(r, "values", file);
    for (auto& c : p.columns)
      if (values.contains(c.descriptor)) c.by_class[key] = readScores(values[c.descriptor], file);
  }
  return p;
}

Comparison buildComparison(const std::vector<ComparisonColumn>& ours, const std::optional<PaperTable>& paper) {
  std::vector<const ComparisonColumn*> cols;
  for (const auto& c : ours) cols.push_back(&c);
  if (paper)
    for (const auto& c : paper->columns) cols.push_back(&c);
  // Row order: the paper's when given (so the table reads like the paper), then every other
  // class in the order of the first file that has it.
  std::vector<std::pair<std::string, std::string>> rows;
  auto have = [&](const std::string& key) {
    return std::any_of(rows.begin(), rows.end(), [&](const auto& r) { return r.first == key; });
  };
  if (paper)
    for (const auto& r : paper->rows) rows.push_back(r);
  for (const auto* c : cols)
    for (const auto& key : c->order)
      if (!have(key)) rows.emplace_back(key, displayClassName(key));

  Comparison out;
  const std::string intro =
      paper ? "Published numbers: " + paper->title + " (data-manifests/paper-results.json).\n\n" : std::string();
  std::string head = "| |", rule = "|---|", csv_head = "class", f1_head = "| F1 |", f1_rule = "|---|";
  for (const auto* c : cols) {
    for (const char* m : {"Recall", "Precision", "Accuracy", "F1-score"}) {
      head += " " + c->name + " " + m + " |";
      rule += "---|";
      csv_head += "," + c->name + " " + m;
    }
    f1_head += " " + c->name + " |";
    f1_rule += "---|";
  }
  out.markdown = intro + head + "\n" + rule + "\n";
  out.csv = csv_head + "\n";
  out.f1_markdown = intro + f1_head + "\n" + f1_rule + "\n";
  for (const auto& [key, printed] : rows) {
    std::string line = "| " + printed + " vs. all |", csv = printed + " vs. all", f1_line = "| " + printed + " |";
    if (csv.find(',') != std::string::npos) csv = "\"" + csv + "\"";
    for (const auto* c : cols) {
      const auto it = c->by_class.find(key);
      if (it == c->by_class.end()) {
        line += " - | - | - | - |";
        csv += ",,,,";
        f1_line += " - |";
        continue;
      }
      const Scores4& s = it->second;
      line += " " + formatPercent(s.recall) + " | " + formatPercent(s.precision) + " | " + formatPercent(s.accuracy) +
              " | " + formatF1(s.f1) + " |";
      csv += "," + csvNumber(s.recall) + "," + csvNumber(s.precision) + "," + csvNumber(s.accuracy) + "," +
             csvNumber(s.f1);
      f1_line += " " + formatF1(s.f1) + " |";
    }
    out.markdown += line + "\n";
    out.csv += csv + "\n";
    out.f1_markdown += f1_line + "\n";
  }
  return out;
}

}  // namespace ccvfh::evaluate
