#include "io/json_file.hpp"

#include <fstream>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/input_error.hpp"

namespace ccvfh::io {

nlohmann::json readJsonFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot be opened", "check the path");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  if (text.empty()) throw InputError(path, "is empty", "expected a JSON document");
  nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) throw InputError(path, "is not valid JSON", "check the file for truncation or typos");
  return j;
}

std::string jsonText(const nlohmann::json& j) { return j.dump(2) + "\n"; }

void writeJsonFile(const std::filesystem::path& path, const nlohmann::json& j) { writeFileAtomic(path, jsonText(j)); }

}  // namespace ccvfh::io
