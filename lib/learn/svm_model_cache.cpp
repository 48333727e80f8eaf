#include "learn/svm_model_cache.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>

#include <nlohmann/json.hpp>

#include "io/content_hash.hpp"

namespace ccvfh::learn {
namespace {
using nlohmann::json;

const char* const kFormat = "ccvfh-model-cache/2";
const char kMagic[] = "ccvfhMC2";

// The large matrices (support vectors, novelty references: some 150,000 floats) go after the
// CBOR document as raw little-endian IEEE 754 arrays, which the document points to by offset and
// count: nlohmann's reader takes a CBOR byte string one byte at a time, which had been a third of
// classify's CPU.
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the cache stores little-endian floats");

struct Arrays {  // the raw section while it is written
  std::string bytes;
  json add(const std::vector<float>& v) {
    const json at = {{"offset", bytes.size()}, {"floats", v.size()}};
    bytes.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float));
    return at;
  }
};

std::vector<float> floatsAt(const json& at, std::string_view raw) {
  const std::size_t offset = at.at("offset").get<std::size_t>(), n = at.at("floats").get<std::size_t>();
  if (offset > raw.size() || n > (raw.size() - offset) / sizeof(float)) throw std::runtime_error("an array lies outside the file");
  std::vector<float> v(n);
  if (n) std::memcpy(v.data(), raw.data() + offset, n * sizeof(float));
  return v;
}

json scalingJson(const FeatureScaling& s) { return {{"mean", s.mean}, {"scale", s.scale}}; }
FeatureScaling scalingOf(const json& j) {
  FeatureScaling s;
  s.mean = j.at("mean").get<std::vector<double>>();
  s.scale = j.at("scale").get<std::vector<double>>();
  return s;
}

json modelJson(const SvmClassifier& m, Arrays& arrays) {
  json grid = json::array();
  for (const GridPoint& p : m.cross_validation.grid)
    grid.push_back({{"C", p.c}, {"gamma", p.gamma}, {"gamma_factor", p.gamma_factor},
                    {"fold_scores", p.fold_scores}, {"mean_score", p.mean_score}});
  json novelty = json::array();
  for (const ClassNovelty& n : m.novelty.classes)
    novelty.push_back({{"rows", n.rows}, {"reference", arrays.add(n.reference)}, {"calibration", n.calibration}});
  json pairs = json::array();
  for (const SvmDecision::Pair& p : m.decision.pairs) pairs.push_back({{"rho", p.rho}, {"alpha", p.alpha}, {"index", p.index}});
  return {{"descriptor", m.descriptor},
          {"dimension", m.dimension},
          {"parameters", m.parameters},
          {"classes", m.classes},
          {"class_counts", m.class_counts},
          {"scaling", scalingJson(m.scaling)},
          {"kernel", kernelName(m.kernel)},
          {"C", m.c},
          {"gamma", m.gamma},
          {"class_weights", {{"mode", m.class_weights_mode}, {"weights", m.class_weights}}},
          {"cross_validation",
           {{"folds", m.cross_validation.folds}, {"seed", m.cross_validation.seed},
            {"score", m.cross_validation.score}, {"chosen", m.cross_validation.chosen}, {"grid", grid}}},
          {"novelty",
           {{"neighbours", m.novelty.neighbours}, {"scaling", scalingJson(m.novelty.scaling)}, {"classes", novelty}}},
          {"reject_below", m.reject_below},
          {"decision",
           {{"rbf", m.decision.rbf}, {"gamma", m.decision.gamma}, {"sv_count", m.decision.sv_count},
            {"support_vectors", arrays.add(m.decision.support_vectors)}, {"pairs", pairs}}}};
}

SvmClassifier modelOf(const json& j, std::string_view raw) {
  SvmClassifier m;
  m.descriptor = j.at("descriptor").get<std::string>();
  m.dimension = j.at("dimension").get<std::size_t>();
  m.parameters = j.at("parameters");
  m.classes = j.at("classes").get<std::vector<std::string>>();
  m.class_counts = j.at("class_counts").get<std::vector<std::size_t>>();
  m.scaling = scalingOf(j.at("scaling"));
  m.kernel = parseKernel(j.at("kernel").get<std::string>());
  m.c = j.at("C").get<double>();
  m.gamma = j.at("gamma").get<double>();
  m.class_weights_mode = j.at("class_weights").at("mode").get<std::string>();
  m.class_weights = j.at("class_weights").at("weights").get<std::vector<double>>();
  const json& v = j.at("cross_validation");
  m.cross_validation.folds = v.at("folds").get<int>();
  m.cross_validation.seed = v.at("seed").get<std::uint64_t>();
  m.cross_validation.score = v.at("score").get<std::string>();
  m.cross_validation.chosen = v.at("chosen").get<std::size_t>();
  for (const json& g : v.at("grid")) {
    GridPoint p;
    p.c = g.at("C").get<double>();
    p.gamma = g.at("gamma").get<double>();
    p.gamma_factor = g.at("gamma_factor").get<double>();
    p.fold_scores = g.at("fold_scores").get<std::vector<double>>();
    p.mean_score = g.at("mean_score").get<double>();
    m.cross_validation.grid.push_back(p);
  }
  const json& nov = j.at("novelty");
  m.novelty.dimension = m.dimension;
  m.novelty.neighbours = nov.at("neighbours").get<int>();
  m.novelty.scaling = scalingOf(nov.at("scaling"));
  for (const json& n : nov.at("classes")) {
    ClassNovelty c;
    c.rows = n.at("rows").get<std::size_t>();
    c.reference = floatsAt(n.at("reference"), raw);
    c.calibration = n.at("calibration").get<std::vector<double>>();
    fitTail(c);
    m.novelty.classes.push_back(std::move(c));
  }
  m.reject_below = j.at("reject_below").get<double>();
  const json& d = j.at("decision");
  m.decision.dimension = m.dimension;
  m.decision.rbf = d.at("rbf").get<bool>();
  m.decision.gamma = d.at("gamma").get<double>();
  m.decision.sv_count = d.at("sv_count").get<std::size_t>();
  m.decision.support_vectors = floatsAt(d.at("support_vectors"), raw);
  for (const json& p : d.at("pairs"))
    m.decision.pairs.push_back({p.at("rho").get<double>(), p.at("alpha").get<std::vector<double>>(),
                                p.at("index").get<std::vector<int>>()});
  return m;
}

// What readClassifierFile checks of model.yml, so that a cache can never hold a model the text
// would have refused.
bool sound(const SvmClassifier& m) {
  const std::size_t dim = m.dimension, k = m.classes.size();
  if (dim == 0 || k < 2 || m.class_counts.size() != k || m.scaling.mean.size() != dim || m.scaling.scale.size() != dim)
    return false;
  if (!m.decision.consistent() || m.decision.classCount() != static_cast<int>(k) || m.decision.dimension != dim)
    return false;
  if (m.cross_validation.chosen >= m.cross_validation.grid.size()) return false;
  const NoveltyModel& n = m.novelty;
  if (n.neighbours < 1 || n.classes.size() != k || n.scaling.mean.size() != dim || n.scaling.scale.size() != dim)
    return false;
  for (const ClassNovelty& c : n.classes)
    if (c.rows < 1 || c.reference.size() != c.rows * dim || c.calibration.empty() ||
        !std::is_sorted(c.calibration.begin(), c.calibration.end()))
      return false;
  return true;
}

}  // namespace

std::filesystem::path modelCachePath(const std::filesystem::path& model) { return model.string() + ".cbor"; }

// The layout: the 8 bytes of kMagic, the CBOR document's length (8 bytes, little-endian), the
// document, the raw arrays, and last the XXH3-64 of everything before it (8 bytes), so that damage
// inside an array, which no structural check could see, is noticed too.
std::string modelCacheBytes(const SvmClassifier& m, std::string_view text) {
  Arrays arrays;
  json doc = modelJson(m, arrays);
  doc["format"] = kFormat;
  doc["model_text"] = {{"size", text.size()},
                       {"fnv1a64", io::hex64(io::fnv1a64(text.data(), text.size()))},
                       {"xxh3_64", io::hex64(io::xxh3_64(text.data(), text.size()))}};
  const std::vector<std::uint8_t> cbor = json::to_cbor(doc);
  std::string out(kMagic, sizeof kMagic - 1);
  const std::uint64_t length = cbor.size();
  out.append(reinterpret_cast<const char*>(&length), sizeof length);
  out.append(cbor.begin(), cbor.end());
  out += arrays.bytes;
  const std::uint64_t h = io::xxh3_64(out.data(), out.size());
  out.append(reinterpret_cast<const char*>(&h), sizeof h);
  return out;
}

std::optional<SvmClassifier> parseModelCache(std::string_view bytes, std::string_view text) {
  const std::size_t head = sizeof kMagic - 1 + sizeof(std::uint64_t);
  if (bytes.size() < head + sizeof(std::uint64_t) || bytes.substr(0, sizeof kMagic - 1) != kMagic) return std::nullopt;
  std::uint64_t length = 0, stored = 0;
  std::memcpy(&length, bytes.data() + sizeof kMagic - 1, sizeof length);
  std::memcpy(&stored, bytes.data() + bytes.size() - sizeof stored, sizeof stored);
  const std::string_view body = bytes.substr(0, bytes.size() - sizeof stored);
  if (length > body.size() - head || io::xxh3_64(body.data(), body.size()) != stored) return std::nullopt;
  try {
    const json doc = json::from_cbor(body.begin() + head, body.begin() + head + static_cast<std::ptrdiff_t>(length));
    if (doc.at("format").get<std::string>() != kFormat) return std::nullopt;
    const json& record = doc.at("model_text");
    if (record.at("size").get<std::uint64_t>() != text.size() ||
        record.at("xxh3_64").get<std::string>() != io::hex64(io::xxh3_64(text.data(), text.size())))
      return std::nullopt;
    const std::string fnv = record.at("fnv1a64").get<std::string>();
    std::uint64_t file_fnv = 0;
    const auto [end, error] = std::from_chars(fnv.data(), fnv.data() + fnv.size(), file_fnv, 16);
    if (fnv.size() != 16 || error != std::errc{} || end != fnv.data() + fnv.size()) return std::nullopt;
    SvmClassifier m = modelOf(doc, body.substr(head + length));
    if (!sound(m)) return std::nullopt;
    m.file_size = text.size();
    m.file_fnv1a64 = file_fnv;
    return m;
  } catch (const std::exception&) {  // nlohmann's parse and type errors, a bad kernel name, an array out of the file
    return std::nullopt;
  }
}

}  // namespace ccvfh::learn
