#include "describe/shards.hpp"

#include <map>
#include <set>
#include <string>

#include "io/content_hash.hpp"
#include "io/input_error.hpp"
#include "io/json_file.hpp"

namespace ccvfh::describe {
namespace fs = std::filesystem;

namespace {

// Everything of the list that reaches the rows: id, label and the file read.
std::string listFingerprint(const std::vector<DescribeItem>& items) {
  std::uint64_t h = io::kFnv1a64Basis;
  for (const auto& it : items)
    for (const std::string& s : {it.id, it.label, it.file.string()}) {
      h = io::fnv1a64(s.data(), s.size(), h);
      h = io::fnv1a64("\0", 1, h);
    }
  return io::hex64(h);
}

struct Part {
  fs::path csv;
  io::FeatureTable table;
  nlohmann::json sidecar;
  nlohmann::json record;
};

const char* kRerun = "re-run that shard's ccvfh-describe --shard";

Part readPart(const fs::path& csv) {
  Part p;
  p.csv = csv;
  const fs::path side = csv.string() + ".json";
  std::error_code ec;
  if (!fs::exists(csv, ec)) throw io::InputError(csv, "is missing", kRerun);
  if (!fs::exists(side, ec)) throw io::InputError(side, "is missing (a part needs its sidecar)", kRerun);
  p.table = io::readFeatureTable(csv);
  p.sidecar = io::readJsonFile(side);
  if (!p.sidecar.is_object() || !p.sidecar.contains("shard") || !p.sidecar["shard"].is_object())
    throw io::InputError(side, "has no \"shard\" record: it is not a part of a sharded run",
                         "pass the files written with --shard I/N");
  p.record = p.sidecar["shard"];
  for (const char* key : {"index", "count", "items", "begin", "end"})
    if (!p.record.contains(key) || !p.record[key].is_number_unsigned())
      throw io::InputError(side, std::string("\"shard\" has no whole number \"") + key + "\"", kRerun);
  for (const char* key : {"inputs", "camera", "ids"})
    if (!p.record.contains(key)) throw io::InputError(side, std::string("\"shard\" has no \"") + key + "\"", kRerun);
  if (!p.record["ids"].is_array()) throw io::InputError(side, "\"shard\".\"ids\" is not a list", kRerun);
  return p;
}

std::string shardName(const nlohmann::json& r) {
  return "shard " + std::to_string(r["index"].get<std::size_t>()) + "/" + std::to_string(r["count"].get<std::size_t>());
}

// The first part is the reference; `p` must come from the same run.
void checkSameRun(const Part& first, const Part& p) {
  const auto differs = [&](const std::string& what) {
    throw io::InputError(p.csv, shardName(p.record) + " is from another run than " + first.csv.string() + " (" +
                                    what + " differs)", "merge the parts of one run; re-run the stale shard");
  };
  if (p.table.descriptor != first.table.descriptor || p.table.dimension != first.table.dimension) differs("descriptor");
  if (p.table.parameters != first.table.parameters) differs("descriptor parameters");
  if (p.record["count"] != first.record["count"]) differs("the shard count N");
  if (p.record["items"] != first.record["items"] || p.record["inputs"] != first.record["inputs"]) differs("the input list");
  if (p.record["camera"] != first.record["camera"]) differs("the camera");
  nlohmann::json a = p.sidecar, b = first.sidecar;
  for (const char* key : {"shard", "skipped", "rows"}) { a.erase(key); b.erase(key); }
  if (a != b) differs("the sidecar settings");
}

}  // namespace

ShardSlice takeShard(const std::vector<DescribeItem>& items, const io::Shard& shard, const io::LoadOptions& load) {
  std::set<std::string> seen;
  for (const auto& it : items)
    if (!seen.insert(it.id).second)
      throw io::InputError(it.file, "is given twice (id " + it.id + ")", "pass each input once when sharding");
  const auto [begin, end] = io::shardRange(items.size(), shard);
  ShardSlice s;
  s.items.assign(items.begin() + static_cast<std::ptrdiff_t>(begin), items.begin() + static_cast<std::ptrdiff_t>(end));
  nlohmann::json ids = nlohmann::json::array();
  for (const auto& it : s.items) ids.push_back(it.id);
  s.record = {{"index", shard.index}, {"count", shard.count}, {"items", items.size()}, {"begin", begin}, {"end", end},
              {"inputs", listFingerprint(items)}, {"camera", load.camera.toJson()}, {"ids", ids}};
  return s;
}

MergedTable mergeShards(const std::vector<fs::path>& paths) {
  if (paths.empty()) throw io::InputError("merge: no part given (pass the features CSVs of every shard)");
  std::vector<Part> parts;
  for (const auto& p : paths) parts.push_back(readPart(p));
  const std::size_t count = parts[0].record["count"].get<std::size_t>();
  std::map<std::size_t, const Part*> by_index;
  for (const Part& p : parts) {
    checkSameRun(parts[0], p);
    const std::size_t index = p.record["index"].get<std::size_t>();
    if (index >= count) throw io::InputError(p.csv, shardName(p.record) + ": index beyond the count", kRerun);
    const auto [it, fresh] = by_index.emplace(index, &p);
    if (!fresh) throw io::InputError(p.csv, shardName(p.record) + " is given twice (also " + it->second->csv.string() + ")",
                                     "pass each part once");
    const auto [begin, end] = io::shardRange(p.record["items"].get<std::size_t>(), {index, count});
    if (p.record["begin"] != begin || p.record["end"] != end || p.record["ids"].size() != end - begin)
      throw io::InputError(p.csv, shardName(p.record) + " does not hold its slice of the input list", kRerun);
  }
  for (std::size_t i = 0; i < count; ++i)
    if (!by_index.count(i))
      throw io::InputError(fs::path{}, "merge: shard " + std::to_string(i) + "/" + std::to_string(count) + " is missing",
                           "run that shard (ccvfh-describe --shard " + std::to_string(i) + "/" + std::to_string(count) +
                               "), then merge all " + std::to_string(count) + " parts");

  MergedTable m;
  m.extra_sidecar = parts[0].sidecar;
  for (const char* key : {"shard", "descriptor", "dimension", "parameters", "rows"}) m.extra_sidecar.erase(key);
  nlohmann::json skipped = nlohmann::json::array();
  m.table.descriptor = parts[0].table.descriptor;
  m.table.dimension = parts[0].table.dimension;
  m.table.parameters = parts[0].table.parameters;
  std::set<std::string> seen;
  for (const auto& [index, p] : by_index) {
    std::set<std::string> own;
    for (const auto& id : p->record["ids"]) {
      if (!id.is_string()) throw io::InputError(p->csv.string() + ".json", "\"shard\".\"ids\" holds a non-string", kRerun);
      const std::string s = id.get<std::string>();
      if (!seen.insert(s).second)
        throw io::InputError(p->csv, "input " + s + " appears in two parts", "re-run the shards of one input list");
      own.insert(s);
    }
    for (std::size_t r = 0; r < p->table.rows(); ++r) {
      if (!own.count(p->table.ids[r]))
        throw io::InputError(p->csv, "row " + std::to_string(r + 1) + " (" + p->table.ids[r] +
                                         ") is not an input of " + shardName(p->record), kRerun);
      m.table.addRow(p->table.ids[r], p->table.labels[r],
                     std::vector<float>(p->table.row(r), p->table.row(r) + p->table.dimension));
    }
    if (p->sidecar.contains("skipped") && p->sidecar["skipped"].is_array())
      for (const auto& s : p->sidecar["skipped"]) skipped.push_back(s);
  }
  if (parts[0].sidecar.contains("skipped")) m.extra_sidecar["skipped"] = skipped;
  return m;
}

}  // namespace ccvfh::describe
