// loadClassifier: the model file's cache when it names this very text (svm_model_cache.hpp) or,
// without a sound one, the checks every other model file gets and OpenCV's parse of the text in
// the module libccvfh_learn_opencv.so (model_reader_module.hpp), so that a classify with a cache
// loads no OpenCV at all.
#include <algorithm>
#include <optional>

#include "io/content_hash.hpp"
#include "io/input_error.hpp"
#include "io/mapped_file.hpp"
#include "learn/model_reader_module.hpp"
#include "learn/model_text_format.hpp"
#include "learn/svm_classifier.hpp"
#include "learn/svm_model_cache.hpp"

namespace ccvfh::learn {
namespace fs = std::filesystem;
namespace {

// The cache beside the model, when there is a sound one of this very text (svm_model_cache.hpp).
std::optional<SvmClassifier> readCache(const fs::path& path, std::string_view text) {
  const fs::path cache = modelCachePath(path);
  std::error_code ec;
  if (!fs::is_regular_file(cache, ec)) return std::nullopt;
  try {
    const io::MappedFile bytes(cache, "model cache");
    return parseModelCache(bytes.bytes(), text);
  } catch (const io::InputError&) {
    return std::nullopt;
  }
}

SvmClassifier readClassifierFile(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw io::InputError(path, "does not exist", "train one with ccvfh-train");
  if (!fs::is_regular_file(path, ec)) throw io::InputError(path, "is not a file", "give the model file, not a folder");
  const io::MappedFile file(path, "model file");
  const std::string_view text = file.bytes();
  if (std::optional<SvmClassifier> cached = readCache(path, text)) return std::move(*cached);
  const std::uint64_t file_hash = checkModelChecksum(text, path);
  SvmClassifier m = modelReaderModule().read(text, path);
  m.file_size = text.size();
  m.file_fnv1a64 = file_hash;
  return m;
}

}  // namespace

// OpenCV 4.6's YAML/JSON parser trusts its input: fuzzing found NUL bytes and mangled
// indentation that make it loop forever, besides gigabyte allocations and stray exceptions.
// A model is a file ccvfh-train wrote, so any damage shows as a checksum mismatch, and the
// damaged text never reaches OpenCV's parser. The node checks of svm_model_reader.cpp remain
// for files whose checksum was forged by hand.
// Returns the FNV-1a of the whole text, which shares all but its last few bytes with the checksum's.
std::uint64_t checkModelChecksum(std::string_view text, const fs::path& path) {
  const std::string redo = "the model file is damaged or was edited; re-train it with ccvfh-train";
  auto control = [](char ch) {
    const auto c = static_cast<unsigned char>(ch);
    return c < 0x20 && c != '\n' && c != '\r' && c != '\t';
  };
  auto refuseControl = [&] {
    const auto c = static_cast<unsigned char>(*std::find_if(text.begin(), text.end(), control));
    throw io::InputError(path, "is not a text file (control byte " + std::to_string(c) + ")", redo);
  };
  // FNV-1a (io/content_hash.hpp) and, in the same pass, whether a control byte occurs: the
  // multiply's latency bounds the loop, so the test is free; as a pass of its own it had been a
  // tenth of classify's CPU on a frame.
  bool any = false;
  auto hashNoting = [&](std::size_t from, std::size_t to, std::uint64_t h) {
    for (std::size_t i = from; i < to; ++i) {
      any |= control(text[i]);
      h = (h ^ static_cast<unsigned char>(text[i])) * io::kFnv1a64Prime;
    }
    return h;
  };
  const std::size_t key = text.rfind(kChecksumKey);
  const std::size_t value = key == std::string::npos ? key : text.find(kChecksumPrefix, key);
  if (value == std::string::npos || value - key > kChecksumKey.size() + 8 ||
      value + kChecksumPrefix.size() + kChecksumPlaceholder.size() > text.size()) {
    if (std::any_of(text.begin(), text.end(), control)) refuseControl();
    throw io::InputError(path, "has no ccvfh/" + kChecksumKey + " (not written by this ccvfh-train, or damaged)", redo);
  }
  // The hash of the text with the stored digits read as the placeholder, in three pieces.
  const std::size_t digits = value + kChecksumPrefix.size(), after = digits + kChecksumPlaceholder.size();
  const std::uint64_t prefix = hashNoting(0, digits, io::kFnv1a64Basis);
  std::uint64_t h = io::fnv1a64(kChecksumPlaceholder.data(), kChecksumPlaceholder.size(), prefix);
  h = hashNoting(after, text.size(), h);
  for (std::size_t i = digits; i < after; ++i) any |= control(text[i]);
  if (any) refuseControl();
  if (text.compare(digits, kChecksumPlaceholder.size(), io::hex64(h)) != 0)
    throw io::InputError(path, "does not match its checksum (ccvfh/" + kChecksumKey + ")", redo);
  return io::fnv1a64(text.data() + digits, text.size() - digits, prefix);
}

SvmClassifier loadClassifier(const fs::path& path) {
  // OpenCV's FileNode accessors assert (cv::Exception) on a node of the wrong kind anywhere in a
  // damaged file; whatever escapes the checks is still a damaged file, not our bug.
  try {
    return readClassifierFile(path);
  } catch (const io::InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw io::InputError(path, std::string("is damaged (") + e.what() + ")", "re-train the model with ccvfh-train");
  }
}

}  // namespace ccvfh::learn
