#pragma once
// model.yml.cbor: the model's numbers, its structure in CBOR (RFC 8949, through nlohmann::json)
// and its large matrices as raw arrays (layout in svm_model_cache.cpp), beside the
// model.yml that ccvfh-train writes. Reading model.yml is OpenCV's YAML/JSON parse of some
// 300,000 numbers, most of ccvfh-eval classify's time on a frame; the cache gives the same
// numbers, bit for bit, in a fraction of it. It names the model text it was made from (size and
// FNV-1a): a cache of any other text, a damaged one or none at all is ignored and model.yml is
// read, so the model file alone is always enough (docs/learn.md, "model.yml layout").
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "learn/svm_classifier.hpp"

namespace ccvfh::learn {

std::filesystem::path modelCachePath(const std::filesystem::path& model);

// The cache of `m`, whose model text has `size` bytes and FNV-1a `fnv1a64`.
std::string modelCacheBytes(const SvmClassifier& m, std::uint64_t size, std::uint64_t fnv1a64);

// The model in `bytes` when they are a sound cache of the text of `size` bytes and FNV-1a
// `fnv1a64`; nothing otherwise. The model has no OpenCV `svm`, only its decision.
std::optional<SvmClassifier> parseModelCache(std::string_view bytes, std::uint64_t size, std::uint64_t fnv1a64);

}  // namespace ccvfh::learn
