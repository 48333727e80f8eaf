#include "io/feature_table.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string_view>
#include <utility>

#include "io/atomic_file.hpp"
#include "io/csv.hpp"
#include "io/input_error.hpp"
#include "io/json_file.hpp"

namespace ccvfh::io {
namespace fs = std::filesystem;

void FeatureTable::addRow(std::string id, std::string label, const std::vector<float>& v) {
  if (dimension == 0 && ids.empty()) dimension = v.size();
  if (v.size() != dimension) throw std::logic_error("FeatureTable::addRow: dimension mismatch");
  ids.push_back(std::move(id));
  labels.push_back(std::move(label));
  values.insert(values.end(), v.begin(), v.end());
}

std::string featureColumnName(const std::string& descriptor, std::size_t i) {
  std::string base = descriptor;
  for (char& c : base)
    if (c == '-') c = '_';
  char num[16];
  std::snprintf(num, sizeof num, "%03zu", i);
  return base + "_" + num;
}

std::string featureTableCsv(const FeatureTable& t) {
  std::string out;
  out.reserve(t.values.size() * 8 + 64);
  out += "id,label";
  for (std::size_t i = 0; i < t.dimension; ++i) out += "," + featureColumnName(t.descriptor, i);
  out += "\n";
  char buf[32];
  for (std::size_t r = 0; r < t.rows(); ++r) {
    out += csvField(t.ids[r]);
    out += ",";
    out += csvField(t.labels[r]);
    const float* v = t.row(r);
    for (std::size_t i = 0; i < t.dimension; ++i) {
      auto res = std::to_chars(buf, buf + sizeof buf, v[i]);
      out += ",";
      out.append(buf, res.ptr);
    }
    out += "\n";
  }
  return out;
}

void writeFeatureTable(const fs::path& csv, const FeatureTable& t, const nlohmann::json& extra_sidecar) {
  writeFeatureTables({{csv, &t, extra_sidecar}});
}

void writeFeatureTables(const std::vector<FeatureTableFile>& files) {
  std::vector<std::string> texts;  // kept alive for the views below
  texts.reserve(2 * files.size());
  std::vector<std::pair<fs::path, std::string_view>> out;
  for (const FeatureTableFile& f : files) {
    const FeatureTable& t = *f.table;
    nlohmann::json side = f.extra_sidecar;
    side["descriptor"] = t.descriptor;
    side["dimension"] = t.dimension;
    side["parameters"] = t.parameters;
    side["rows"] = t.rows();
    texts.push_back(jsonText(side));
    texts.push_back(featureTableCsv(t));
  }
  // All complete before any is renamed (a full disk leaves no sidecar of a CSV that is not
  // there); each sidecar renamed before its CSV: a reader that finds the CSV can rely on it.
  for (std::size_t k = 0; k < files.size(); ++k) {
    out.emplace_back(fs::path(files[k].csv.string() + ".json"), texts[2 * k]);
    out.emplace_back(files[k].csv, texts[2 * k + 1]);
  }
  writeFilesAtomic(out);
}

FeatureTable readFeatureTable(const fs::path& csv) {
  std::ifstream file(csv, std::ios::binary);
  if (!file) throw InputError(csv, "cannot be opened", "check the path");
  std::stringstream text;
  text << file.rdbuf();
  FeatureTable t = parseFeatureCsv(text.str(), csv.string());
  const fs::path side = csv.string() + ".json";
  std::error_code ec;
  if (fs::exists(side, ec)) {
    const nlohmann::json j = readJsonFile(side);
    const auto name = requireKey<std::string>(j, "descriptor", side);
    const auto dim = requireKey<std::size_t>(j, "dimension", side);
    if (name != t.descriptor || dim != t.dimension)
      throw InputError(side, "says " + name + "/" + std::to_string(dim) + " but the CSV holds " + t.descriptor + "/" +
                                 std::to_string(t.dimension), "the sidecar belongs to another features file");
    if (j.contains("parameters")) t.parameters = j["parameters"];
  }
  return t;
}

FeatureTable parseFeatureCsv(const std::string& text, const std::string& name) {
  const fs::path csv(name);
  std::istringstream in(text);
  FeatureTable t;
  std::string line;
  std::vector<std::string> cells;
  if (!std::getline(in, line)) throw InputError(csv, "is empty", "expected a features.csv written by ccvfh-describe");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  // A spreadsheet that saved the file as "UTF-8 CSV" starts it with a byte-order mark.
  if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
  if (!splitCsvRecord(line, cells) || cells.size() < 3 || cells[0] != "id" || cells[1] != "label")
    throw InputError(csv, "line 1: header must start with \"id,label,\" followed by one column per bin",
                     "expected a features.csv written by ccvfh-describe");
  t.dimension = cells.size() - 2;
  const std::string& first = cells[2];
  const auto us = first.rfind('_');
  if (us == std::string::npos || us == 0)
    throw InputError(csv, "line 1: column \"" + first + "\" is not <descriptor>_000", "");
  t.descriptor = first.substr(0, us);
  for (char& c : t.descriptor)
    if (c == '_') c = '-';
  for (std::size_t i = 0; i < t.dimension; ++i)
    if (cells[2 + i] != featureColumnName(t.descriptor, i))
      throw InputError(csv, "line 1: column " + std::to_string(i + 3) + " is \"" + cells[2 + i] + "\", expected \"" +
                                featureColumnName(t.descriptor, i) + "\"", "the header is damaged");

  std::size_t lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (!splitCsvRecord(line, cells)) throw InputError(csv, "line " + std::to_string(lineno) + ": unterminated quote", "");
    if (cells.size() != t.dimension + 2)
      throw InputError(csv, "line " + std::to_string(lineno) + ": " + std::to_string(cells.size()) +
                                " columns, the header has " + std::to_string(t.dimension + 2), "the file is ragged or truncated");
    t.ids.push_back(cells[0]);
    t.labels.push_back(cells[1]);
    for (std::size_t i = 0; i < t.dimension; ++i) {
      const std::string& s = cells[2 + i];
      float v = 0;
      auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
      if (ec != std::errc() || p != s.data() + s.size() || s.empty())
        throw InputError(csv, "line " + std::to_string(lineno) + ", column " + std::to_string(i + 3) + ": \"" +
                                  s.substr(0, 20) + "\" is not a number", "");
      if (!std::isfinite(v))
        throw InputError(csv, "line " + std::to_string(lineno) + ", column " + std::to_string(i + 3) + ": " + s +
                                  " is not a finite number", "re-run ccvfh-describe; a NaN means a broken descriptor");
      t.values.push_back(v);
    }
  }
  return t;
}

}  // namespace ccvfh::io
