#pragma once
// `ccvfh-eval compare`: several metrics.json side by side in the paper's layout (Tables I and
// II: Recall | Precision | Accuracy | F1-score per descriptor, one row per "X vs. all"), with the
// paper's published numbers (data-manifests/paper-results.json) as optional extra columns.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ccvfh::evaluate {

struct Scores4 {
  double recall = 0, precision = 0, accuracy = 0, f1 = 0;
};

struct ComparisonColumn {
  std::string name;        // shown in the header, e.g. "Color-CVFH"
  std::string descriptor;  // e.g. "color-cvfh": how a paper column is matched
  bool published = false;  // true for the paper's numbers
  std::map<std::string, Scores4> by_class;  // key: classKey(class)
  std::vector<std::string> order;           // keys in the file's class order
};

struct ComparisonOptions {
  std::vector<std::string> names;  // display names, one per metrics file (default: descriptor)
  std::optional<std::string> paper_table;  // "table1" | "table2"
  std::filesystem::path paper_results;     // data-manifests/paper-results.json
  void check(std::size_t inputs) const;    // throws io::InputError naming the option
};

// Reads one metrics.json written by `ccvfh-eval classify`.
ComparisonColumn readMetricsColumn(const std::filesystem::path& metrics);

// The paper's columns of one table, in the paper's descriptor order, plus its row order and
// display names (key -> "Cereal box").
struct PaperTable {
  std::string title;
  std::vector<ComparisonColumn> columns;
  std::vector<std::pair<std::string, std::string>> rows;  // (key, printed name)
};
PaperTable readPaperTable(const std::filesystem::path& file, const std::string& table);

struct Comparison {
  std::string markdown;     // every score of every column (comparison.md)
  std::string csv;
  std::string f1_markdown;  // F1 alone, one column per descriptor (comparison-f1.md): a table to read
};

// Rows: the first input's classes in its order, then classes only the others or the paper have.
// Each published column follows our columns; a cell without a value is "-" (Markdown) or empty (CSV).
Comparison buildComparison(const std::vector<ComparisonColumn>& ours, const std::optional<PaperTable>& paper);

}  // namespace ccvfh::evaluate
