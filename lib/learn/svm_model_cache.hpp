#pragma once
// model.yml.cbor: the model's numbers, its structure in CBOR (RFC 8949, through nlohmann::json)
// and its large matrices as raw arrays (layout in svm_model_cache.cpp), beside the
// model.yml that ccvfh-train writes. Reading model.yml is OpenCV's YAML/JSON parse of some
// 300,000 numbers, most of ccvfh-eval classify's time on a frame; the cache gives the same
// numbers, bit for bit, in a fraction of it. It names the model text it was made from (size and
// XXH3-64): a cache of any other text, a damaged one or none at all is ignored and model.yml is
// read, so the model file alone is always enough (docs/learn.md, "model.yml layout"). The text
// that ccvfh-train checked needs no second check of its FNV-1a checksum when it is, byte for
// byte, the text the cache names: the cache keeps that FNV-1a for the reports.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "learn/svm_classifier.hpp"

namespace ccvfh::learn {

std::filesystem::path modelCachePath(const std::filesystem::path& model);

// The cache of `m`, whose model.yml holds `text`.
std::string modelCacheBytes(const SvmClassifier& m, std::string_view text);

// The model in `bytes` when they are a sound cache of `text`, with file_size and file_fnv1a64
// set; nothing otherwise. The model has no OpenCV `svm`, only its decision.
std::optional<SvmClassifier> parseModelCache(std::string_view bytes, std::string_view text);

}  // namespace ccvfh::learn
