#include "grasp/predictions.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "io/csv.hpp"
#include "io/input_error.hpp"

namespace ccvfh::grasp {
std::vector<Prediction> parsePredictions(const std::string& text, const std::string& name) {
  auto fail = [&](int line, const std::string& what) {
    throw io::InputError(name, "line " + std::to_string(line) + ": " + what,
                         "expected the predictions.csv of ccvfh-eval classify (id,label,predicted,score)");
  };
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> cells;
  std::vector<Prediction> out;
  std::set<std::string> seen;
  int n = 0;
  std::size_t columns = 0, svm_class = 0;  // 0: no svm_class column
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (n == 1) {
      if (!io::splitCsvRecord(line, cells) || cells.size() < 4 || cells[0] != "id" || cells[1] != "label" ||
          cells[2] != "predicted" || cells[3] != "score")
        fail(1, "the header is not id,label,predicted,score");
      columns = cells.size();
      for (std::size_t c = 4; c < cells.size(); ++c)
        if (cells[c] == "svm_class") svm_class = c;
      continue;
    }
    if (line.empty()) continue;
    if (!io::splitCsvRecord(line, cells)) fail(n, "unterminated quote");
    if (cells.size() != columns)
      fail(n, std::to_string(cells.size()) + " cells where the header has " + std::to_string(columns));
    Prediction p;
    p.id = cells[0];
    p.label = cells[1];
    p.predicted = cells[2];
    p.line = n;
    if (svm_class) p.svm_class = cells[svm_class];
    if (p.id.empty()) fail(n, "empty id");
    if (p.predicted.empty()) fail(n, "empty predicted class");
    if (!cells[3].empty()) {
      char* end = nullptr;
      const double v = std::strtod(cells[3].c_str(), &end);
      if (end != cells[3].c_str() + cells[3].size() || !std::isfinite(v))
        fail(n, "score \"" + cells[3] + "\" is not a finite number");
      p.score = v;
    }
    if (!seen.insert(p.id).second) fail(n, "id \"" + p.id + "\" appears twice");
    out.push_back(std::move(p));
  }
  if (n == 0) throw io::InputError(name, "is empty", "expected the predictions.csv of ccvfh-eval classify");
  return out;
}

std::vector<Prediction> readPredictions(const std::filesystem::path& csv) {
  std::ifstream in(csv, std::ios::binary);
  if (!in) throw io::InputError(csv, "cannot be opened", "check the path");
  std::stringstream ss;
  ss << in.rdbuf();
  return parsePredictions(ss.str(), csv.string());
}

}  // namespace ccvfh::grasp
