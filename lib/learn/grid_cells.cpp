#include "learn/grid_cells.hpp"

#include <map>

#include "io/content_hash.hpp"
#include "io/input_error.hpp"
#include "io/json_file.hpp"
#include "learn/svm_classifier.hpp"

namespace ccvfh::learn {
namespace fs = std::filesystem;

namespace {

// The rows as the grid search sees them: ids, labels and the exact float bits.
std::string tableFingerprint(const io::FeatureTable& t) {
  std::uint64_t h = io::kFnv1a64Basis;
  const auto add = [&](const std::string& s) { h = io::fnv1a64(s.data(), s.size() + 1, h); };  // with its NUL
  add(t.descriptor);
  add(t.parameters.dump());
  for (std::size_t i = 0; i < t.rows(); ++i) {
    add(t.ids[i]);
    add(t.labels[i]);
  }
  h = io::fnv1a64(t.values.data(), t.values.size() * sizeof(float), h);
  return io::hex64(h);
}

const char* kRerun = "re-run ccvfh-train cells for that shard with the same features and options";

}  // namespace

nlohmann::json gridSettings(const io::FeatureTable& t, const TrainOptions& o) {
  nlohmann::json s = {{"features", tableFingerprint(t)}, {"rows", t.rows()},       {"kernel", kernelName(o.kernel)},
                      {"folds", o.folds},                {"seed", std::to_string(o.seed)}, {"c_grid", o.c_grid},
                      {"gamma_grid", o.kernel == Kernel::Rbf ? o.gamma_grid : std::vector<double>{}},
                      {"class_weights", o.class_weights == ClassWeights::Auto ? "auto" : "none"}};
  // Only when given, so that the parts of a run without weights read as before.
  for (const ColumnWeight& c : o.column_weights)
    s["column_weights"].push_back({{"first", c.first}, {"last", c.last}, {"weight", c.weight}});
  return s;
}

nlohmann::json scoreCellPart(const io::FeatureTable& t, const TrainOptions& o, const std::string& file,
                             const io::Shard& shard, const io::ProgressCallback& progress) {
  const std::size_t total = gridCellCount(o);
  const auto [first, last] = io::shardRange(total, shard);
  const std::vector<double> scores = scoreGridCells(t, o, file, first, last, progress);
  return {{"tool", "ccvfh-train cells"}, {"settings", gridSettings(t, o)}, {"cells", total},
          {"shard", {{"index", shard.index}, {"count", shard.count}}}, {"first", first}, {"scores", scores}};
}

std::vector<double> readCellScores(const std::vector<fs::path>& parts, const io::FeatureTable& t,
                                   const TrainOptions& o) {
  if (parts.empty()) throw io::InputError("--cell-scores: no part given");
  const nlohmann::json settings = gridSettings(t, o);
  const std::size_t total = gridCellCount(o);
  std::vector<double> scores(total, 0.0);
  std::vector<const fs::path*> owner(total, nullptr);
  std::map<std::size_t, const fs::path*> shards;
  std::size_t count = 0;
  for (const fs::path& p : parts) {
    const nlohmann::json j = io::readJsonFile(p);
    if (!j.is_object() || j.value("tool", "") != "ccvfh-train cells" || !j.contains("settings") ||
        !j.contains("scores") || !j["scores"].is_array() || !j.contains("first") || !j["first"].is_number_unsigned() ||
        !j.contains("shard") || !j["shard"].is_object())
      throw io::InputError(p, "is not a cell-scores part of ccvfh-train cells", kRerun);
    if (j["settings"] != settings)
      throw io::InputError(p, "is from another run (its features or grid-search options differ from these)",
                           "pass the parts made from this features file with the same options");
    const std::size_t index = j["shard"].value("index", std::size_t{0}), n = j["shard"].value("count", std::size_t{0});
    if (count == 0) count = n;
    if (n != count) throw io::InputError(p, "is shard " + std::to_string(index) + "/" + std::to_string(n) +
                                             " but the first part is of " + std::to_string(count) + " shards",
                                         "merge the parts of one run");
    const auto [it, fresh] = shards.emplace(index, &p);
    if (!fresh) throw io::InputError(p, "shard " + std::to_string(index) + "/" + std::to_string(n) +
                                            " is given twice (also " + it->second->string() + ")", "pass each part once");
    const std::size_t first = j["first"].get<std::size_t>();
    const auto& s = j["scores"];
    if (first + s.size() > total) throw io::InputError(p, "holds cells beyond the grid's " + std::to_string(total), kRerun);
    for (std::size_t k = 0; k < s.size(); ++k) {
      if (!s[k].is_number()) throw io::InputError(p, "score " + std::to_string(k) + " is not a number", kRerun);
      if (owner[first + k])
        throw io::InputError(p, "cell " + std::to_string(first + k) + " is also in " + owner[first + k]->string(),
                             "merge the parts of one run");
      owner[first + k] = &p;
      scores[first + k] = s[k].get<double>();
    }
  }
  for (std::size_t c = 0; c < total; ++c)
    if (!owner[c]) {
      std::string missing;
      for (std::size_t i = 0; i < count; ++i)
        if (!shards.count(i)) { missing = std::to_string(i) + "/" + std::to_string(count); break; }
      throw io::InputError("--cell-scores: cell " + std::to_string(c) + " of " + std::to_string(total) +
                           " is in no part" + (missing.empty() ? "" : " (shard " + missing + " is missing)") +
                           " (run ccvfh-train cells for it, then fit again)");
    }
  return scores;
}

}  // namespace ccvfh::learn
